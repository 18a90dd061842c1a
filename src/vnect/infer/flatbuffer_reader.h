#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include "vnect/core/status.h"

namespace vnect::infer {

// A bounds-checked reader of the FlatBuffer wire format (little-endian), enough to walk the TFLite
// schema without generated code. Every offset is checked against the buffer before it is followed,
// so a truncated or hostile file yields kDataLoss naming the field (`what`), never an
// out-of-bounds read. The reader holds a view: the bytes must outlive it and every table it
// returns.
class FlatTable;

// A vector field: `size()` elements of `elem_size` bytes starting at `data()`, all inside the
// buffer.
class FlatVector {
 public:
  FlatVector() = default;
  size_t size() const { return size_; }
  const uint8_t* data() const { return data_; }

  // Element i of a scalar vector (T = int32_t, uint8_t, ...). CHECKs i < size().
  template <typename T>
  T Get(size_t i) const {
    CHECK_LT(i, size_);
    T value;
    std::memcpy(&value, data_ + i * sizeof(T), sizeof(T));
    return value;
  }

 private:
  friend class FlatTable;
  FlatVector(const uint8_t* data, size_t size) : data_(data), size_(size) {}

  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
};

class FlatTable {
 public:
  // The root table of `buffer`.
  static StatusOr<FlatTable> Root(std::span<const uint8_t> buffer);

  // Scalar field `id` (0-based schema field index), or `default_value` when absent.
  template <typename T>
  StatusOr<T> Scalar(int id, T default_value, std::string_view what) const {
    VNECT_ASSIGN_OR_RETURN(uint32_t offset, FieldOffset(id, sizeof(T), what));
    if (offset == 0) return default_value;
    T value;
    std::memcpy(&value, buffer_.data() + pos_ + offset, sizeof(T));
    return value;
  }

  bool Has(int id) const;

  // Sub-table field `id`; kDataLoss if absent (check Has() first where it is optional).
  StatusOr<FlatTable> Table(int id, std::string_view what) const;
  // Vector of `elem_size`-byte scalars; an absent field is an empty vector.
  StatusOr<FlatVector> Vector(int id, size_t elem_size, std::string_view what) const;
  // String field; an absent field is "".
  StatusOr<std::string> String(int id, std::string_view what) const;
  // Number of entries of a vector-of-tables field and entry i of it.
  StatusOr<size_t> TableVectorSize(int id, std::string_view what) const;
  StatusOr<FlatTable> TableVectorAt(int id, size_t i, std::string_view what) const;

 private:
  FlatTable(std::span<const uint8_t> buffer, size_t pos, size_t vtable, uint16_t vtable_size,
            uint16_t table_size)
      : buffer_(buffer),
        pos_(pos),
        vtable_(vtable),
        vtable_size_(vtable_size),
        table_size_(table_size) {}

  static StatusOr<FlatTable> At(std::span<const uint8_t> buffer, size_t pos, std::string_view what);
  // Offset of field `id` inside the table (0 = absent), checked to hold `field_size` bytes.
  StatusOr<uint32_t> FieldOffset(int id, size_t field_size, std::string_view what) const;
  // Follows the uoffset stored in field `id`; 0 when absent.
  StatusOr<size_t> FollowOffset(int id, std::string_view what) const;
  StatusOr<FlatVector> VectorAt(size_t pos, size_t elem_size, std::string_view what) const;

  std::span<const uint8_t> buffer_;
  size_t pos_ = 0;
  size_t vtable_ = 0;
  uint16_t vtable_size_ = 0;
  uint16_t table_size_ = 0;
};

}  // namespace vnect::infer
