// Checkpoints: the binary state of components. A stateful class lists its mutable fields
// once, in a member `template <class A> void State(A& a) { a(x_)(y_); }`; StateWriter and
// StateReader walk the same list, so what is saved is what is restored, field by field and
// bit for bit. Parameters and workspace that every use overwrites are not state and are
// not listed. Values are stored in the machine's own layout: a checkpoint resumes on the
// build and machine that wrote it, which is what it is for.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>
#include <cstring>
#include <optional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace mmc {

// The 64-bit FNV-1a hash: the checksum of map files and checkpoints.
inline std::uint64_t Fnv1a(const char* data, std::size_t n) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

namespace state_io {

template <class T>
struct IsStdArray : std::false_type {};
template <class T, std::size_t N>
struct IsStdArray<std::array<T, N>> : std::true_type {};
template <class T>
struct IsStdVector : std::false_type {};
template <class T, class Al>
struct IsStdVector<std::vector<T, Al>> : std::true_type {};
template <class T>
struct IsOptional : std::false_type {};
template <class T>
struct IsOptional<std::optional<T>> : std::true_type {};
template <class T>
struct IsQuaternion : std::false_type {};
template <class S, int O>
struct IsQuaternion<Eigen::Quaternion<S, O>> : std::true_type {};
// random engines and distributions: state through their stream operators
template <class T>
inline constexpr bool kIsRandom = std::is_same_v<T, std::mt19937_64> ||
                                  std::is_same_v<T, std::mt19937> ||
                                  std::is_same_v<T, std::normal_distribution<double>>;

}  // namespace state_io

class StateWriter {
 public:
  template <class T>
  StateWriter& operator()(const T& x) {
    Put(x);
    return *this;
  }
  const std::string& bytes() const { return out_; }

 private:
  void Raw(const void* p, std::size_t n) {
    if (n) out_.append(static_cast<const char*>(p), n);
  }
  template <class T>
  void Put(const T& x) {
    using namespace state_io;
    if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      Raw(&x, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      Put(static_cast<std::uint64_t>(x.size()));
      Raw(x.data(), x.size());
    } else if constexpr (std::is_base_of_v<Eigen::PlainObjectBase<T>, T>) {
      Put(static_cast<std::int64_t>(x.rows()));
      Put(static_cast<std::int64_t>(x.cols()));
      Raw(x.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(x.size()));
    } else if constexpr (IsQuaternion<T>::value) {
      Put(x.coeffs().eval());
    } else if constexpr (IsStdArray<T>::value) {
      for (const auto& e : x) Put(e);
    } else if constexpr (IsStdVector<T>::value) {
      Put(static_cast<std::uint64_t>(x.size()));
      for (std::size_t i = 0; i < x.size(); ++i) Put(static_cast<typename T::value_type>(x[i]));
    } else if constexpr (IsOptional<T>::value) {
      Put(x.has_value());
      if (x) Put(*x);
    } else if constexpr (kIsRandom<T>) {
      std::ostringstream s;
      s << x;
      Put(s.str());
    } else {
      const_cast<T&>(x).State(*this);  // State only reads through a writer
    }
  }

  std::string out_;
};

class StateReader {
 public:
  // `source` names the checkpoint in errors.
  StateReader(std::string bytes, std::string source) : in_(std::move(bytes)), source_(std::move(source)) {}

  template <class T>
  StateReader& operator()(T& x) {
    Get(x);
    return *this;
  }
  // Throws unless every byte was read.
  void Finish() const {
    if (at_ != in_.size()) Fail("unexpected bytes at the end");
  }
  [[noreturn]] void Fail(const std::string& what) const {
    throw std::runtime_error(source_ + ": " + what);
  }

 private:
  void Raw(void* p, std::size_t n) {
    if (n == 0) return;  // an empty array may have no storage at all
    if (n > in_.size() - at_) Fail("truncated");
    std::memcpy(p, in_.data() + at_, n);
    at_ += n;
  }
  template <class T>
  void Get(T& x) {
    using namespace state_io;
    if constexpr (std::is_same_v<T, bool>) {
      std::uint8_t b;
      Raw(&b, 1);
      if (b > 1) Fail("corrupt (a flag is neither 0 nor 1)");
      x = b;
    } else if constexpr (std::is_arithmetic_v<T> || std::is_enum_v<T>) {
      Raw(&x, sizeof(T));
    } else if constexpr (std::is_same_v<T, std::string>) {
      std::uint64_t n;
      Get(n);
      if (n > in_.size() - at_) Fail("truncated");
      x.assign(in_.data() + at_, n);
      at_ += n;
    } else if constexpr (std::is_base_of_v<Eigen::PlainObjectBase<T>, T>) {
      std::int64_t rows, cols;
      Get(rows);
      Get(cols);
      const bool fits = (T::RowsAtCompileTime == Eigen::Dynamic || rows == T::RowsAtCompileTime) &&
                        (T::ColsAtCompileTime == Eigen::Dynamic || cols == T::ColsAtCompileTime);
      if (!fits || rows < 0 || cols < 0 ||
          static_cast<std::uint64_t>(rows) * static_cast<std::uint64_t>(cols) >
              (in_.size() - at_) / sizeof(typename T::Scalar)) {
        Fail("corrupt (a matrix of the wrong size)");
      }
      x.resize(rows, cols);
      Raw(x.data(), sizeof(typename T::Scalar) * static_cast<std::size_t>(x.size()));
    } else if constexpr (IsQuaternion<T>::value) {
      Eigen::Matrix<typename T::Scalar, 4, 1> c;
      Get(c);
      x.coeffs() = c;
    } else if constexpr (IsStdArray<T>::value) {
      for (auto& e : x) Get(e);
    } else if constexpr (IsStdVector<T>::value) {
      std::uint64_t n;
      Get(n);
      if (n > in_.size() - at_) Fail("truncated");
      x.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        typename T::value_type e;
        Get(e);
        x[i] = e;
      }
    } else if constexpr (IsOptional<T>::value) {
      bool has;
      Get(has);
      if (has) {
        typename T::value_type e{};
        Get(e);
        x = e;
      } else {
        x.reset();
      }
    } else if constexpr (kIsRandom<T>) {
      std::string text;
      Get(text);
      std::istringstream s(text);
      s >> x;
      if (!s) Fail("corrupt random state");
    } else {
      x.State(*this);
    }
  }

  std::string in_;
  std::string source_;
  std::size_t at_ = 0;
};

}  // namespace mmc
