// The binary files' one codec (checkpoint.qs, the specimen cache, replay.qsr): plain values and
// arrays in native byte order appended to a string, read back with bounds checks, and the FNV-1a
// checksum (core/measure.h) that ends a checkpoint and each block of a replay file. For the same
// build on the same machine; each file's format tag says which layout follows.
#pragma once

#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

#include "app/sim/error.h"

namespace qs::app {

// Appends values: pod as its bytes, vec as its length (u64) then its elements, str likewise.
struct ByteWriter {
  std::string out;
  template <class T>
  void pod(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    pod<std::uint64_t>(v.size());
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  void str(const std::string& s) {
    pod<std::uint64_t>(s.size());
    out += s;
  }
};

// Reads what ByteWriter wrote from in[pos..end). Running past `end` throws InputError naming
// `path` and the kind of file (`what`, e.g. "checkpoint").
struct ByteReader {
  const std::string& in;
  std::size_t pos = 0;
  std::string path;
  std::string what = "checkpoint";
  std::size_t end = std::string::npos;  // npos: the end of `in`

  std::size_t limit() const { return end == std::string::npos ? in.size() : end; }
  [[noreturn]] void damaged() const { throw InputError(path + ": " + what + " is truncated or damaged"); }
  void need(std::size_t n) const {
    if (n > limit() || pos > limit() - n) damaged();
  }
  template <class T>
  void pod(T& v) {
    need(sizeof v);
    std::memcpy(static_cast<void*>(&v), in.data() + pos, sizeof v);
    pos += sizeof v;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    std::uint64_t n = 0;
    pod(n);
    if (n > limit()) damaged();
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(static_cast<void*>(v.data()), in.data() + pos, n * sizeof(T));
    pos += n * sizeof(T);
  }
  void str(std::string& s) {
    std::uint64_t n = 0;
    pod(n);
    need(n);
    s.assign(in.data() + pos, n);
    pos += n;
  }
};

template <class T>
struct IsVector : std::false_type {};
template <class T, class A>
struct IsVector<std::vector<T, A>> : std::true_type {};

// Each value in order, for both directions (io: a ByteWriter with const values, or a
// ByteReader): vectors by vec, strings by str, the rest by pod.
template <class IO, class... T>
void fields(IO& io, T&... values) {
  const auto one = [&io](auto& v) {
    using V = std::remove_const_t<std::remove_reference_t<decltype(v)>>;
    if constexpr (IsVector<V>::value) {
      io.vec(v);
    } else if constexpr (std::is_same_v<V, std::string>) {
      io.str(v);
    } else {
      io.pod(v);
    }
  };
  (one(values), ...);
}

// The bytes of a regular file, whole; InputError naming the file (as a `what`) when it is
// missing, not a regular file (a link to /dev/zero would never end) or unreadable.
std::string readWholeFile(const std::string& path, const char* what);

}  // namespace qs::app
