// Error reporting without exceptions: embedded users build with -fno-exceptions
// -fno-rtti and no heap, so configuration errors travel as values.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <new>
#include <type_traits>
#include <utility>

namespace fuzzyarm {

// What went wrong, for code that branches on it: firmware has no use for the text. Every place
// that makes an Error names one (Error::make takes it first); docs/DESIGN.md, "Error kinds",
// tabulates them, and from Python the kind is the exception's `kind` attribute.
enum class ErrorKind : std::uint8_t {
  none = 0,         // no error: a default-constructed Error
  invalid_value,    // a value outside its domain: not finite, negative, out of its range, not a rotation
  size_mismatch,    // sizes or joint counts that must agree do not
  parse_error,      // text that cannot be read: a line of a .fis file, a rule in words
  limit_exceeded,   // more than a fixed capacity holds (joints, inputs, terms, rules, samples,
                    // breakpoints), or beyond the range of fixed point or of the scalar type
  unsupported,      // valid, but not in this build or scalar type (fixed point, a norm left out)
  system_call,      // an operating-system call failed (scheduling, memory locking, sockets, threads)
  deadline_missed,  // the realtime loop overran more periods in a row than allowed
  out_of_memory,    // a host-side buffer could not be allocated (recording a simulation)
};
inline constexpr int kErrorKindCount = 9;

// The kind's name as the docs and Python spell it ("invalid_value").
constexpr const char* error_kind_name(ErrorKind kind) noexcept {
  switch (kind) {
    case ErrorKind::none:
      return "none";
    case ErrorKind::invalid_value:
      return "invalid_value";
    case ErrorKind::size_mismatch:
      return "size_mismatch";
    case ErrorKind::parse_error:
      return "parse_error";
    case ErrorKind::limit_exceeded:
      return "limit_exceeded";
    case ErrorKind::unsupported:
      return "unsupported";
    case ErrorKind::system_call:
      return "system_call";
    case ErrorKind::deadline_missed:
      return "deadline_missed";
    case ErrorKind::out_of_memory:
      return "out_of_memory";
  }
  return "unknown";
}

// A kind and a fixed-capacity message, built without printf or heap (printf's float formatting
// drags newlib's malloc-using dtoa into firmware).
class Error {
 public:
  static constexpr std::size_t kCapacity = 192;

  Error() noexcept { text_[0] = '\0'; }

  template <class... Parts>
  static Error make(ErrorKind kind, const Parts&... parts) noexcept {
    Error e;
    e.kind_ = kind;
    (e.append(parts), ...);
    return e;
  }

  ErrorKind kind() const noexcept { return kind_; }
  const char* message() const noexcept { return text_; }
  bool empty() const noexcept { return size_ == 0; }

  Error& append(const char* s) noexcept {
    while (s && *s && size_ + 1 < kCapacity) text_[size_++] = *s++;
    text_[size_] = '\0';
    return *this;
  }
  Error& append(char c) noexcept {
    const char s[2] = {c, '\0'};
    return append(s);
  }
  template <class Int,
            std::enable_if_t<
                std::is_integral_v<Int> && !std::is_same_v<Int, char> && !std::is_same_v<Int, bool>, int> = 0>
  Error& append(Int v) noexcept {
    char buf[24];
    int n = 0;
    const bool negative = v < 0;
    unsigned long long u =
        negative ? 0ULL - static_cast<unsigned long long>(v) : static_cast<unsigned long long>(v);
    do {
      buf[n++] = static_cast<char>('0' + u % 10);
      u /= 10;
    } while (u != 0);
    if (negative) append('-');
    while (n > 0) append(buf[--n]);
    return *this;
  }
  Error& append(bool b) noexcept { return append(b ? "true" : "false"); }
  Error& append(float v) noexcept { return append(static_cast<double>(v)); }
  // Seven significant digits in scientific form when needed, e.g. -1.5, 2.5e-07, nan, inf.
  Error& append(double v) noexcept {
    if (std::isnan(v)) return append("nan");
    if (std::isinf(v)) return append(v > 0 ? "inf" : "-inf");
    if (v < 0) {
      append('-');
      v = -v;
    }
    if (v == 0.0) return append('0');
    int exponent = 0;
    while (v >= 10.0) {
      v /= 10.0;
      ++exponent;
    }
    while (v < 1.0) {
      v *= 10.0;
      --exponent;
    }
    // v in [1, 10): round to 7 significant digits.
    long long digits = static_cast<long long>(v * 1e6 + 0.5);
    if (digits >= 10000000LL) {
      digits /= 10;
      ++exponent;
    }
    char mant[8];
    for (int i = 6; i >= 0; --i) {
      mant[i] = static_cast<char>('0' + digits % 10);
      digits /= 10;
    }
    int last = 6;
    while (last > 0 && mant[last] == '0') --last;  // strip trailing zeros
    const bool plain = exponent >= -4 && exponent < 7;
    if (plain && exponent >= 0) {
      for (int i = 0; i <= exponent; ++i) append(i <= last ? mant[i] : '0');
      if (last > exponent) {
        append('.');
        for (int i = exponent + 1; i <= last; ++i) append(mant[i]);
      }
    } else if (plain) {
      append("0.");
      for (int i = 0; i < -exponent - 1; ++i) append('0');
      for (int i = 0; i <= last; ++i) append(mant[i]);
    } else {
      append(mant[0]);
      if (last > 0) {
        append('.');
        for (int i = 1; i <= last; ++i) append(mant[i]);
      }
      append('e');
      append(exponent);
    }
    return *this;
  }

 private:
  char text_[kCapacity];
  std::size_t size_ = 0;
  ErrorKind kind_ = ErrorKind::none;
};

// Either a value or an Error (like C++23 std::expected). Factories return it;
// nothing in fuzzyarm throws.
template <class T>
class Result {
 public:
  Result(const T& value) noexcept(std::is_nothrow_copy_constructible_v<T>) : ok_(true) {
    new (&storage_) T(value);
  }
  Result(T&& value) noexcept(std::is_nothrow_move_constructible_v<T>) : ok_(true) {
    new (&storage_) T(std::move(value));
  }
  Result(const Error& error) noexcept : ok_(false), error_(error) {}
  Result(const Result& other) : ok_(other.ok_), error_(other.error_) {
    if (ok_) new (&storage_) T(other.value());
  }
  Result(Result&& other) noexcept(std::is_nothrow_move_constructible_v<T>)
      : ok_(other.ok_), error_(other.error_) {
    if (ok_) new (&storage_) T(std::move(other.value()));
  }
  Result& operator=(const Result&) = delete;
  Result& operator=(Result&&) = delete;
  ~Result() {
    if (ok_) value().~T();
  }

  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  // Precondition: ok().
  T& value() noexcept { return *std::launder(reinterpret_cast<T*>(&storage_)); }
  const T& value() const noexcept { return *std::launder(reinterpret_cast<const T*>(&storage_)); }
  T* operator->() noexcept { return &value(); }
  const T* operator->() const noexcept { return &value(); }
  T& operator*() noexcept { return value(); }
  const T& operator*() const noexcept { return value(); }
  // Precondition: !ok().
  const Error& error() const noexcept { return error_; }

 private:
  bool ok_;
  Error error_;
  alignas(T) unsigned char storage_[sizeof(T)];
};

// For validation steps that produce no value.
class Status {
 public:
  Status() noexcept = default;
  Status(const Error& e) noexcept : ok_(false), error_(e) {}
  static Status success() noexcept { return Status(); }
  bool ok() const noexcept { return ok_; }
  explicit operator bool() const noexcept { return ok_; }
  const Error& error() const noexcept { return error_; }

 private:
  bool ok_ = true;
  Error error_;
};

}  // namespace fuzzyarm
