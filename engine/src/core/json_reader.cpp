// SPDX-License-Identifier: MIT
#include "fx/json_reader.h"

#include <algorithm>

#include "text_util.h"

namespace fx {

namespace {

using nlohmann::json;

// A too-deep value's pointer is cut after this many tokens: the start says where it is.
constexpr size_t kShownPointerTokens = 8;

// Positions in the text, for "file:line:col".
void line_and_column(std::string_view text, size_t byte, int& line, int& column) {
  line = 1;
  column = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
  }
}

// Where the first array or object nested `depth` levels deep opens. Only asked after the parser
// stopped there, so the text before it is valid JSON and a plain bracket count (strings skipped)
// finds the same place.
size_t offset_of_depth(std::string_view text, size_t depth) {
  size_t level = 0;
  bool in_string = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++level > depth) return i;
    } else if ((c == ']' || c == '}') && level > 0) {
      --level;
    }
  }
  return text.size();
}

std::string escape_pointer_token(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

// nlohmann's DOM builder, plus the JSON pointer of the value being read, a refusal to open a
// container deeper than kMaxJsonDepth, and the details of a parse error (position, token), which
// the DOM parser would otherwise throw away.
class TrackingSax : public nlohmann::detail::json_sax_dom_parser<json> {
 public:
  using Base = nlohmann::detail::json_sax_dom_parser<json>;
  explicit TrackingSax(json& root) : Base(root, true) {}

  bool null() { return value_done(Base::null()); }
  bool boolean(bool v) { return value_done(Base::boolean(v)); }
  bool number_integer(number_integer_t v) { return value_done(Base::number_integer(v)); }
  bool number_unsigned(number_unsigned_t v) { return value_done(Base::number_unsigned(v)); }
  bool number_float(number_float_t v, const string_t& s) { return value_done(Base::number_float(v, s)); }
  bool string(string_t& v) { return value_done(Base::string(v)); }
  bool binary(binary_t& v) { return value_done(Base::binary(v)); }
  bool start_object(std::size_t n) { return enter(false) && Base::start_object(n); }
  bool key(string_t& k) {
    frames_.back().key = k;
    return Base::key(k);
  }
  bool end_object() {
    frames_.pop_back();
    return value_done(Base::end_object());
  }
  bool start_array(std::size_t n) { return enter(true) && Base::start_array(n); }
  bool end_array() {
    frames_.pop_back();
    return value_done(Base::end_array());
  }
  template <class Exception>
  bool parse_error(std::size_t position, const std::string& token, const Exception& ex) {
    error_id = ex.id;
    error_position = position;
    error_token = token;
    error_what = ex.what();
    error_pointer = pointer(frames_.size());
    return false;
  }

  bool too_deep = false;
  int error_id = 0;
  std::size_t error_position = 0;
  std::string error_token, error_what, error_pointer;

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
  };
  std::vector<Frame> frames_;

  bool enter(bool array) {
    if (frames_.size() >= static_cast<size_t>(kMaxJsonDepth)) {
      too_deep = true;
      error_pointer = pointer(kShownPointerTokens);
      return false;
    }
    frames_.push_back({array, 0, {}});
    return true;
  }
  bool value_done(bool ok) {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
    return ok;
  }
  std::string pointer(size_t max_tokens) const {
    std::string out;
    for (size_t i = 0; i < frames_.size() && i < max_tokens; ++i) {
      const Frame& f = frames_[i];
      out += "/" + (f.array ? std::to_string(f.index) : escape_pointer_token(f.key));
    }
    if (frames_.size() > max_tokens) out += "/...";
    return out;
  }
};

// Records where every value of `text` starts, by JSON pointer. Only called on text that parsed
// (no more than kMaxJsonDepth deep), so the walk needs no error reporting: an explicit stack of
// open containers, no recursion. Every read is bounds-checked all the same (`peek`), so text it
// misjudges can only give wrong positions.
void record_positions(std::string_view text, JsonPositions& out) {
  size_t i = 0;
  int line = 1, column = 1;
  auto peek = [&] { return i < text.size() ? text[i] : '\0'; };
  auto advance = [&] {
    if (i >= text.size()) return;
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++i;
  };
  auto blank = [&] {
    while (peek() == ' ' || peek() == '\t' || peek() == '\n' || peek() == '\r') advance();
  };
  auto skip_string = [&] {  // at the opening quote; returns the raw token with its quotes
    const size_t start = i;
    advance();
    while (i < text.size() && text[i] != '"') {
      if (text[i] == '\\') advance();
      advance();
    }
    advance();
    return text.substr(start, std::min(i, text.size()) - start);
  };
  struct Open {
    bool array;
    size_t index;
    size_t pointer_size;  // the container's own pointer is pointer[0, pointer_size)
  };
  std::vector<Open> open;
  std::string pointer;
  // A key as the parser decoded it (escapes resolved), as a pointer token.
  auto member = [&] {
    std::string_view raw = skip_string();
    std::string key;
    if (raw.find('\\') == std::string_view::npos) {
      key = raw.size() >= 2 ? std::string(raw.substr(1, raw.size() - 2)) : std::string();
    } else if (const json decoded = json::parse(raw, nullptr, false); decoded.is_string()) {
      key = decoded.get<std::string>();
    }
    pointer.resize(open.back().pointer_size);
    pointer += "/" + escape_pointer_token(key);
    blank();
    advance();  // ':'
  };
  // nlohmann skips a UTF-8 byte order mark; columns still count its bytes, as syntax errors do.
  if (text.starts_with("\xEF\xBB\xBF")) advance(), advance(), advance();
  for (;;) {
    blank();
    out[pointer] = {line, column};
    const char c = peek();
    if (c == '{' || c == '[') {
      advance();
      open.push_back({c == '[', 0, pointer.size()});
      blank();
      if (peek() == '}' || peek() == ']') {
        advance();
        open.pop_back();
      } else if (c == '{') {
        member();
        continue;
      } else {
        pointer += "/0";
        continue;
      }
    } else if (c == '"') {
      skip_string();
    } else {
      while (i < text.size() && text[i] != ',' && text[i] != ']' && text[i] != '}' && text[i] != ' ' &&
             text[i] != '\t' && text[i] != '\n' && text[i] != '\r')
        advance();
      if (i >= text.size()) return;
    }
    // After a value: close containers until one goes on with a next element.
    for (;;) {
      if (open.empty() || i >= text.size()) return;
      blank();
      if (peek() == ',') {
        advance();
        blank();
        if (open.back().array) {
          pointer.resize(open.back().pointer_size);
          pointer += "/" + std::to_string(++open.back().index);
        } else {
          member();
        }
        break;
      }
      advance();  // '}' or ']'
      pointer.resize(open.back().pointer_size);
      open.pop_back();
    }
  }
}

}  // namespace

JsonPosition position_of(const JsonPositions& positions, std::string_view pointer) {
  for (std::string p(pointer);;) {
    if (auto it = positions.find(p); it != positions.end()) return it->second;
    if (p.empty()) return {};
    const size_t slash = p.rfind('/');
    p.resize(slash == std::string::npos ? 0 : slash);
  }
}

json parse_json_bounded(std::string_view text, const std::string& source_name, const JsonReadOptions& options) {
  auto fail = [&](std::string_view in, size_t byte, const std::string& pointer, const std::string& message) {
    int line = 0, column = 0;
    line_and_column(in, byte, line, column);
    throw InputError({{source_name, line, column, "", pointer, message, DiagnosticKind::Syntax}});
  };
  // A number beyond double range is a parse error to nlohmann. When the caller wants to go on,
  // it is recorded, overwritten in a copy of the text by a null padded to the same length (so
  // every later position still matches the original) and the text is parsed again.
  std::string patched;
  std::string_view input = text;
  for (;;) {
    json root;
    TrackingSax sax(root);
    if (json::sax_parse(input, &sax)) {
      if (options.positions) record_positions(input, *options.positions);
      return root;
    }
    if (sax.too_deep)
      fail(input, offset_of_depth(input, kMaxJsonDepth), sax.error_pointer,
           "arrays and objects nested more than " + std::to_string(kMaxJsonDepth) + " levels deep");
    const std::size_t pos = std::min(sax.error_position, input.size());
    const std::size_t token_size = sax.error_token.size();
    const std::size_t token_start = pos >= token_size ? pos - token_size : 0;
    const bool token_here = input.substr(token_start, token_size) == sax.error_token;
    if (sax.error_id == 406 && token_here && token_size >= 4 && options.non_finite && options.non_finite->size() < 16) {
      NonFiniteNumber number{sax.error_pointer, sax.error_token, 0, 0};
      line_and_column(input, token_start, number.line, number.column);
      options.non_finite->push_back(std::move(number));
      if (patched.empty()) patched = std::string(text);
      patched.replace(token_start, token_size, "null" + std::string(token_size - 4, ' '));
      input = patched;
      continue;
    }
    std::string what = sax.error_what;
    auto at = what.find("syntax error");
    // nlohmann quotes what it last read, which may be a megabyte-long string.
    what = shorten(at == std::string::npos ? what : what.substr(at), 200);
    if (sax.error_id == 406) {
      fail(input, token_start, sax.error_pointer,
           shorten(sax.error_token, 60) + " is not a finite number (JSON numbers must fit a double)");
    } else if (what.find("unexpected end of input") != std::string::npos) {
      fail(input, input.size(), "", "invalid " + options.what + ": " + what);
    } else if (what.find("unexpected string literal") != std::string::npos ||
               what.find("unexpected number literal") != std::string::npos) {
      // A value where something else belongs (often a missing comma): point at its start and show it.
      fail(input, token_start, "", "invalid " + options.what + ": " + what + "; found " + shorten(sax.error_token, 60));
    }
    // A lexer error or a misplaced bracket: the position is the last character read.
    fail(input, pos > 0 ? pos - 1 : 0, "", "invalid " + options.what + ": " + what);
  }
}

}  // namespace fx
