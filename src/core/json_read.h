// cohbench core — reading JSON files that a user hands in (checkpoints, stats.json, summaries).
//
// One layer for every reader, so that a corrupted file names itself: the file, the key (as a
// JSON pointer, "/dem/step") and what was expected. A reader parses with parse_json_file() and
// walks the document through JsonIn, whose at(), get<T>() and iteration mirror nlohmann's but
// throw InvalidParameter with that context instead of the library's bare message:
//   ckpt/checkpoint.json: not valid JSON at line 1, column 4097 (byte 4096): unexpected end of input
//   ckpt/checkpoint.json: /dem/step: expected an integer in [-9223372036854775808, 9223372036854775807], found string "12"
//   ckpt/checkpoint.json: /statistics: key "block_n" is missing
// A corrupt or mistaken file is bad input (exit 2, docs/conventions.md "Input files"); a file
// that cannot be read at all is reported by read_file.
// get<T>() checks the JSON type and, for integers, the range of T (a double such as 1e300 read
// into an int is refused, not cast).
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "core/error.h"
#include "core/json.h"

namespace cohbench {

/// Parses `text` (the content of `origin`); a syntax error throws InvalidParameter
/// "<origin>: not valid JSON at line L, column C (byte B): <reason>".
Json parse_json_text(const std::string& text, const std::string& origin);
/// read_file(path) + parse_json_text(text, path).
Json parse_json_file(const std::filesystem::path& path);
/// nlohmann's message without its "[json.exception.type_error.302] " prefix.
std::string json_reason(const Json::exception& e);

class JsonIn {
 public:
  /// A view of `j` (which must outlive it) found in `file` at JSON pointer `pointer`.
  JsonIn(const Json& j, std::string file = "", std::string pointer = "")  // NOLINT: implicit by design
      : j_(&j), file_(std::move(file)), ptr_(std::move(pointer)) {}

  const Json& json() const { return *j_; }
  const std::string& file() const { return file_; }
  /// JSON pointer of this value ("" is the document itself, shown as "/").
  const std::string& pointer() const { return ptr_; }

  bool contains(std::string_view key) const { return j_->is_object() && j_->contains(key); }
  /// Member `key`; throws naming the file and pointer if this is not an object or lacks it.
  JsonIn at(std::string_view key) const;
  /// Element `i`; throws if this is not an array or too short.
  JsonIn at(std::size_t i) const;
  JsonIn operator[](std::size_t i) const { return at(i); }
  /// The value as JSON text (for messages).
  std::string dump() const { return j_->dump(-1, ' ', false, Json::error_handler_t::replace); }
  std::size_t size() const { return j_->size(); }
  bool empty() const { return j_->empty(); }
  bool is_null() const { return j_->is_null(); }
  bool is_object() const { return j_->is_object(); }
  bool is_array() const { return j_->is_array(); }
  bool is_string() const { return j_->is_string(); }
  bool is_number() const { return j_->is_number(); }

  /// The value as T, type-checked: arithmetic types (integers range-checked), bool,
  /// std::string, std::vector<U> and std::array<U, N> of those; any other T goes through
  /// nlohmann's conversion with its error wrapped.
  template <class T>
  T get() const;
  /// Member `key` as T, or `fallback` when absent (a present member of the wrong type throws).
  template <class T>
  T value(std::string_view key, T fallback) const {
    return contains(key) ? at(key).get<T>() : fallback;
  }

  /// Iteration over an array's elements (an object or scalar throws: readers expect arrays).
  class iterator {
   public:
    iterator(const JsonIn* parent, std::size_t i) : p_(parent), i_(i) {}
    JsonIn operator*() const { return p_->at(i_); }
    iterator& operator++() { ++i_; return *this; }
    bool operator!=(const iterator& o) const { return i_ != o.i_; }
   private:
    const JsonIn* p_;
    std::size_t i_;
  };
  iterator begin() const { require_array(); return {this, 0}; }
  iterator end() const { return {this, j_->is_array() ? j_->size() : 0}; }

  /// Throws InvalidParameter "<file>: <pointer>: <what>".
  [[noreturn]] void fail(const std::string& what) const;
  /// "<file>: <pointer>" (the place this value came from).
  std::string where() const;

 private:
  void require_array() const;
  [[noreturn]] void expected(const std::string& what) const;
  template <class I>
  I integer() const;
  double real() const;

  const Json* j_;
  std::string file_, ptr_;
};

// ---- get<T> ---------------------------------------------------------------
namespace json_read_detail {
template <class T> struct is_std_vector : std::false_type {};
template <class U, class A> struct is_std_vector<std::vector<U, A>> : std::true_type {};
template <class T> struct is_std_array : std::false_type {};
template <class U, std::size_t N> struct is_std_array<std::array<U, N>> : std::true_type {};
}  // namespace json_read_detail

template <class I>
I JsonIn::integer() const {
  using L = std::numeric_limits<I>;
  const std::string range = "an integer in [" + std::to_string(L::min()) + ", " + std::to_string(L::max()) + "]";
  if (j_->is_number_unsigned()) {
    const auto u = j_->get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(L::max())) expected(range);
    return static_cast<I>(u);
  }
  if (j_->is_number_integer()) {
    const auto s = j_->get<std::int64_t>();
    if constexpr (std::is_signed_v<I>) {
      if (s < static_cast<std::int64_t>(L::min()) || s > static_cast<std::int64_t>(L::max())) expected(range);
    } else {
      if (s < 0 || static_cast<std::uint64_t>(s) > static_cast<std::uint64_t>(L::max())) expected(range);
    }
    return static_cast<I>(s);
  }
  if (j_->is_number_float()) {  // an integral double within range (e.g. 3.0) is accepted
    const double d = j_->get<double>();
    // the bounds as doubles: L::max() + 1 is a power of two, exactly representable
    const double hi = std::ldexp(1.0, L::digits);
    const double lo = std::is_signed_v<I> ? -hi : 0.0;
    if (std::isfinite(d) && d == std::floor(d) && d >= lo && d < hi) return static_cast<I>(d);
  }
  expected(range);
}

template <class T>
T JsonIn::get() const {
  if constexpr (std::is_same_v<T, bool>) {
    if (!j_->is_boolean()) expected("true or false");
    return j_->get<bool>();
  } else if constexpr (std::is_integral_v<T>) {
    return integer<T>();
  } else if constexpr (std::is_floating_point_v<T>) {
    return static_cast<T>(real());
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!j_->is_string()) expected("a string");
    return j_->get<std::string>();
  } else if constexpr (json_read_detail::is_std_vector<T>::value) {
    require_array();
    T out;
    out.reserve(j_->size());
    for (std::size_t i = 0; i < j_->size(); ++i) out.push_back(at(i).template get<typename T::value_type>());
    return out;
  } else if constexpr (json_read_detail::is_std_array<T>::value) {
    T out{};
    if (!j_->is_array() || j_->size() != out.size()) expected("an array of " + std::to_string(out.size()) + " elements");
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = at(i).template get<typename T::value_type>();
    return out;
  } else {
    try {
      return j_->get<T>();
    } catch (const Json::exception& e) {
      fail(json_reason(e));
    }
  }
}

}  // namespace cohbench
