// SPDX-License-Identifier: MIT
#pragma once
// The one way fxplorer writes a user's file: into a temporary sibling, checked and renamed over
// the target only when it is verified whole, so a failed or interrupted write (a full disk, a
// quota, an I/O error) never leaves a half-written file, never replaces a good one, and leaves no
// temporary behind.
//
// Testing hook: FX_INJECT_WRITE_FAILURE=N makes write_all fail with ENOSPC ("No space left on
// device") once this process has written N bytes through it, as a disk that fills up after N
// bytes would (every fxplorer writer goes through write_all, so one variable covers them all; a
// non-number is refused at the first write). Unset or empty: off. Tests in one process use
// inject_write_failure_after instead.
#include <cstddef>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

namespace fx {

// The FX_INJECT_WRITE_FAILURE hook from code: fail once `bytes` more bytes are written
// (counting from now); a negative number turns it off.
void inject_write_failure_after(long long bytes);

// "PATH: cannot write: why" as std::runtime_error (exit 1 at the command boundary).
[[noreturn]] void throw_write_error(const std::filesystem::path& path, const std::string& why);

// Writes all of `size` bytes to the open file `fd`, retrying short writes and EINTR. Throws
// throw_write_error(target, strerror) on the first failure. `target` is the file the user asked
// for (the message names it, not the temporary).
void write_all(int fd, const char* data, std::size_t size, const std::filesystem::path& target);

// Calls `write(temporary)`, which writes the whole file at that path and throws on failure, then
// flushes it to the disk (fsync), runs `verify(temporary)` when given (it throws when the file is
// not what was meant to be written: a size, an image header), and renames the temporary over
// `path`. On any failure the temporary is removed, `path` is untouched and the exception goes
// on (a failed flush or rename throws "PATH: cannot write: why").
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write,
                      const std::function<void(const std::filesystem::path& temporary)>& verify = {});

// Writes bytes atomically, every write and the close checked and the size on disk compared with
// what was meant. Throws std::runtime_error "PATH: cannot write: why".
void write_file_atomically(const std::filesystem::path& path, std::string_view bytes);

// Every byte of `fd` from offset 0, read with pread (its file position is left alone): a memfd
// that captured a library's or a child process's output. Stops at the first error.
std::string read_whole_fd(int fd);

// Copies the whole of the open file `from_fd` (read from its start) to a new file at `to`
// through write_all, fsync'd and closed with every step checked. Returns the bytes copied.
std::size_t copy_fd_to_file(int from_fd, const std::filesystem::path& to, const std::filesystem::path& target);

}  // namespace fx
