// SPDX-License-Identifier: GPL-3.0-or-later
// Byte archives for checkpoints. checkpoint/state_fields.hpp lists the
// fields once, as calls of field(); ArchiveWriter appends them, ArchiveSizer
// counts them, ArchiveReader reads them back and turns any shortfall into a
// failed read instead of an overrun. A vector is its length (uint64) and its
// elements. Layout is the host's native one (the header records the byte
// order and refuses others).
#pragma once

#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace gg {

class ArchiveWriter {
public:
    template <class T>
    void field(const T& x) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        const auto* p = reinterpret_cast<const unsigned char*>(&x);
        bytes_.insert(bytes_.end(), p, p + sizeof(T));
    }
    template <class T>
    void field(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        const uint64_t n = v.size();
        field(n);
        const auto* p = reinterpret_cast<const unsigned char*>(v.data());
        bytes_.insert(bytes_.end(), p, p + n * sizeof(T));
    }
    std::vector<unsigned char>& bytes() { return bytes_; }

private:
    std::vector<unsigned char> bytes_;
};

// Counts the bytes ArchiveWriter would append, without writing them (so that
// asking a checkpoint's size costs no copy of the state).
class ArchiveSizer {
public:
    template <class T>
    void field(const T&) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        size_ += sizeof(T);
    }
    template <class T>
    void field(const std::vector<T>& v) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        size_ += sizeof(uint64_t) + v.size() * sizeof(T);
    }
    size_t size() const { return size_; }

private:
    size_t size_ = 0;
};

class ArchiveReader {
public:
    ArchiveReader(const unsigned char* data, size_t size) : p_(data), left_(size) {}

    template <class T>
    void field(T& x) {
        static_assert(std::is_trivially_copyable<T>::value, "plain data only");
        if (!ok_ || left_ < sizeof(T)) {
            ok_ = false;
            x = T{};
            return;
        }
        std::memcpy(&x, p_, sizeof(T));
        p_ += sizeof(T);
        left_ -= sizeof(T);
    }
    // A bool is one byte, 0 or 1; any other value fails the read (it would
    // not be a valid bool).
    void field(bool& x) {
        uint8_t b = 0;
        field(b);
        if (b > 1) ok_ = false;
        x = b == 1;
    }
    template <class T>
    void field(std::vector<T>& v) {
        uint64_t n = 0;
        field(n);
        if (!ok_ || n > left_ / sizeof(T)) {
            ok_ = false;
            v.clear();
            return;
        }
        v.resize(static_cast<size_t>(n));
        if (n) std::memcpy(v.data(), p_, static_cast<size_t>(n) * sizeof(T));
        p_ += n * sizeof(T);
        left_ -= static_cast<size_t>(n) * sizeof(T);
    }
    bool ok() const { return ok_; }
    size_t left() const { return left_; }

private:
    const unsigned char* p_;
    size_t left_;
    bool ok_ = true;
};

// FNV-1a, 64 bit: every step is a bijection of the state, so any change of a
// single byte changes the result. An integrity check, not a cryptographic one.
inline constexpr uint64_t kFnvOffset = 0xcbf29ce484222325ULL;
inline uint64_t fnv1a64(const unsigned char* p, size_t n, uint64_t h = kFnvOffset) {
    for (size_t k = 0; k < n; ++k) {
        h ^= p[k];
        h *= 0x100000001b3ULL;
    }
    return h;
}

}  // namespace gg
