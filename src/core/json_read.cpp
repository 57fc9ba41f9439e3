// cohbench core — reading JSON files that a user hands in (see json_read.h).
#include "core/json_read.h"

#include <algorithm>

#include "core/atomic_file.h"

namespace cohbench {

namespace {
/// A JSON pointer token: "~" and "/" escaped as RFC 6901 says.
std::string pointer_token(std::string_view key) {
  std::string out;
  for (char c : key) {
    if (c == '~') out += "~0";
    else if (c == '/') out += "~1";
    else out += c;
  }
  return out;
}

/// A short rendering of a found value for a message: its type and, for scalars, the value.
std::string found(const Json& j) {
  std::string what = j.type_name();
  if (j.is_primitive()) {
    std::string text = j.dump(-1, ' ', false, Json::error_handler_t::replace);
    if (text.size() > 60) text = text.substr(0, 57) + "...";
    what += " " + text;
  } else {
    what += " of " + std::to_string(j.size()) + (j.is_array() ? " elements" : " keys");
  }
  return what;
}
}  // namespace

Json parse_json_text(const std::string& text, const std::string& origin) {
  if (text.find_first_not_of(" \t\r\n") == std::string::npos)
    throw InvalidParameter(origin + ": empty (expected a JSON document)");
  try {
    return Json::parse(text);
  } catch (const Json::parse_error& e) {
    // nlohmann's byte is 1-based and points at the character that stopped the parser (one past
    // the end for truncated input); line and column are counted here from the text itself.
    const std::size_t byte = std::min<std::size_t>(e.byte, text.size() + 1);
    std::size_t line = 1, col = 1;
    for (std::size_t i = 0; i + 1 < byte && i < text.size(); ++i) {
      if (text[i] == '\n') ++line, col = 1;
      else ++col;
    }
    std::string reason = e.what();
    const auto c = reason.find("column ");
    const auto colon = c == std::string::npos ? std::string::npos : reason.find(": ", c);
    if (colon != std::string::npos) reason = reason.substr(colon + 2);
    const bool truncated = e.byte > text.size();
    throw InvalidParameter(origin + ": not valid JSON at line " + std::to_string(line) + ", column " + std::to_string(col) +
                           " (byte " + std::to_string(byte) + " of " + std::to_string(text.size()) + ")" +
                           (truncated ? ", the file ends early (truncated?)" : "") + ": " + reason);
  } catch (const Json::exception& e) {
    // syntactically valid but not representable, e.g. "number overflow parsing '1e400'"
    throw InvalidParameter(origin + ": not valid JSON: " + json_reason(e));
  }
}

std::string json_reason(const Json::exception& e) {
  std::string reason = e.what();
  const auto close = reason.find("] ");
  if (reason.rfind("[json.exception", 0) == 0 && close != std::string::npos) reason = reason.substr(close + 2);
  return reason;
}

Json parse_json_file(const std::filesystem::path& path) { return parse_json_text(read_file(path), path.string()); }

std::string JsonIn::where() const {
  return (file_.empty() ? std::string("JSON") : file_) + ": " + (ptr_.empty() ? std::string("/") : ptr_);
}

void JsonIn::fail(const std::string& what) const { throw InvalidParameter(where() + ": " + what); }

void JsonIn::expected(const std::string& what) const { fail("expected " + what + ", found " + found(*j_)); }

void JsonIn::require_array() const {
  if (!j_->is_array()) expected("an array");
}

JsonIn JsonIn::at(std::string_view key) const {
  if (!j_->is_object()) expected("an object with key \"" + std::string(key) + "\"");
  const auto it = j_->find(key);
  if (it == j_->end()) fail("key \"" + std::string(key) + "\" is missing");
  return JsonIn(*it, file_, ptr_ + "/" + pointer_token(key));
}

JsonIn JsonIn::at(std::size_t i) const {
  require_array();
  if (i >= j_->size())
    fail("element " + std::to_string(i) + " is missing (the array has " + std::to_string(j_->size()) + ")");
  return JsonIn((*j_)[i], file_, ptr_ + "/" + std::to_string(i));
}

double JsonIn::real() const {
  if (!j_->is_number()) expected("a number");
  return j_->get<double>();
}

}  // namespace cohbench
