// SPDX-License-Identifier: MIT
#include "fx/atomic_write.h"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <vector>

namespace fx {

namespace {

// A name no concurrent writer in this or another process picks (the viewer's autosave and its
// background render may write at once): pid plus a counter. Hidden, beside the target, so the
// rename stays on one file system.
std::filesystem::path temporary_sibling(const std::filesystem::path& path) {
  static std::atomic<unsigned> counter{0};
  const std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  return dir / ("." + path.filename().string() + ".tmp" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
}

// FX_INJECT_WRITE_FAILURE (atomic_write.h): the bytes this process may write before write_all
// fails with ENOSPC; -1 when off. The variable is read at the first write unless a test set it.
constexpr long long kBudgetUnread = -2;
std::atomic<long long> write_budget{kBudgetUnread};
std::atomic<long long> bytes_written{0};

long long injected_write_budget() {
  long long budget = write_budget.load();
  if (budget != kBudgetUnread) return budget;
  const char* text = std::getenv("FX_INJECT_WRITE_FAILURE");
  budget = -1;
  if (text != nullptr && *text != '\0') {
    char* end = nullptr;
    errno = 0;
    budget = std::strtoll(text, &end, 10);
    if (*end != '\0' || budget < 0 || errno != 0)
      throw std::runtime_error(std::string("FX_INJECT_WRITE_FAILURE=") + text +
                               ": expected the number of bytes to write before a write fails");
  }
  write_budget = budget;
  return budget;
}

// Closes a descriptor on scope exit unless released (the checked close is the caller's).
class FileDescriptor {
 public:
  explicit FileDescriptor(int fd) : fd_(fd) {}
  FileDescriptor(const FileDescriptor&) = delete;
  FileDescriptor& operator=(const FileDescriptor&) = delete;
  ~FileDescriptor() {
    if (fd_ >= 0) ::close(fd_);
  }
  int get() const { return fd_; }
  // The close whose error matters: on NFS and some FUSE file systems a full disk shows only here.
  void close_checked(const std::filesystem::path& target) {
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw_write_error(target, std::strerror(errno));
  }

 private:
  int fd_;
};

// fsync, which a pipe or a terminal refuses with EINVAL: nothing of theirs is on a disk.
void flush_to_disk(int fd, const std::filesystem::path& target) {
  if (::fsync(fd) != 0 && errno != EINVAL) throw_write_error(target, std::strerror(errno));
}

void sync_file(const std::filesystem::path& file, const std::filesystem::path& target) {
  FileDescriptor fd(::open(file.c_str(), O_RDONLY | O_CLOEXEC));
  if (fd.get() < 0) throw_write_error(target, std::strerror(errno));
  flush_to_disk(fd.get(), target);
  fd.close_checked(target);
}

// After the rename: the folder's entry reaches the disk too. Best effort: the file is in place
// and whole whatever this says, and some file systems refuse fsync on a folder.
void sync_folder_of(const std::filesystem::path& path) {
  const std::filesystem::path dir = path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path();
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

void check_size(const std::filesystem::path& file, std::uintmax_t expected, const std::filesystem::path& target) {
  std::error_code ec;
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  if (ec) throw_write_error(target, ec.message());
  if (size != expected)
    throw_write_error(
        target, "the file on disk has " + std::to_string(size) + " of its " + std::to_string(expected) + " bytes");
}

int create_file(const std::filesystem::path& file, const std::filesystem::path& target) {
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
  if (fd < 0) throw_write_error(target, std::strerror(errno));
  return fd;
}

}  // namespace

void inject_write_failure_after(long long bytes) {
  bytes_written = 0;
  write_budget = bytes < 0 ? -1 : bytes;
}

void throw_write_error(const std::filesystem::path& path, const std::string& why) {
  throw std::runtime_error(path.string() + ": cannot write: " + why);
}

void write_all(int fd, const char* data, std::size_t size, const std::filesystem::path& target) {
  const long long budget = injected_write_budget();
  while (size > 0) {
    std::size_t chunk = size;
    if (budget >= 0) {
      const long long left = budget - bytes_written.load();
      if (left <= 0) throw_write_error(target, std::strerror(ENOSPC));
      chunk = std::min<std::size_t>(chunk, static_cast<std::size_t>(left));
    }
    const ssize_t n = ::write(fd, data, chunk);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(target, std::strerror(errno));
    }
    if (n == 0) throw_write_error(target, std::strerror(ENOSPC));  // no progress and no error: nothing fits
    bytes_written += n;
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temporary)>& write,
                      const std::function<void(const std::filesystem::path& temporary)>& verify) {
  // A pipe, a terminal or a device (`-o /dev/stdout`, a FIFO), directly or through a symlink:
  // there is no file to replace, and a rename would put a regular file where the device was
  // (as root, /dev/stdout itself). The bytes go straight to it; nothing is read back.
  std::error_code status_error;
  const auto status = std::filesystem::status(path, status_error);
  if (!status_error && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status) &&
      !std::filesystem::is_directory(status)) {
    write(path);
    return;
  }
  const std::filesystem::path tmp = temporary_sibling(path);
  try {
    write(tmp);
    sync_file(tmp, path);
    if (verify) verify(tmp);
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw_write_error(path, ec.message());
  } catch (...) {
    std::error_code ignore;
    std::filesystem::remove(tmp, ignore);
    throw;
  }
  sync_folder_of(path);
}

void write_file_atomically(const std::filesystem::path& path, std::string_view bytes) {
  write_atomically(
      path,
      [&](const std::filesystem::path& tmp) {
        FileDescriptor fd(create_file(tmp, path));
        write_all(fd.get(), bytes.data(), bytes.size(), path);
        flush_to_disk(fd.get(), path);
        fd.close_checked(path);
      },
      [&](const std::filesystem::path& tmp) { check_size(tmp, bytes.size(), path); });
}

std::string read_whole_fd(int fd) {
  std::string out;
  char buffer[4096];
  for (off_t at = 0;;) {
    const ssize_t n = ::pread(fd, buffer, sizeof buffer, at);
    if (n <= 0) break;
    out.append(buffer, static_cast<size_t>(n));
    at += n;
  }
  return out;
}

std::size_t copy_fd_to_file(int from_fd, const std::filesystem::path& to, const std::filesystem::path& target) {
  FileDescriptor out(create_file(to, target));
  std::vector<char> buffer(1 << 20);
  std::size_t total = 0;
  for (off_t offset = 0;;) {
    const ssize_t n = ::pread(from_fd, buffer.data(), buffer.size(), offset);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw_write_error(target, std::string("cannot read the encoded file back: ") + std::strerror(errno));
    }
    if (n == 0) break;
    write_all(out.get(), buffer.data(), static_cast<std::size_t>(n), target);
    offset += n;
    total += static_cast<std::size_t>(n);
  }
  flush_to_disk(out.get(), target);
  out.close_checked(target);
  std::error_code ec;
  if (std::filesystem::is_regular_file(to, ec)) check_size(to, total, target);  // a pipe has no size to compare
  return total;
}

}  // namespace fx
