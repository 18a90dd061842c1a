#include "vnect/infer/flatbuffer_reader.h"

#include <limits>

namespace vnect::infer {
namespace {

template <typename T>
T Load(std::span<const uint8_t> buffer, size_t pos) {
  T value;
  std::memcpy(&value, buffer.data() + pos, sizeof(T));
  return value;
}

Status Truncated(std::string_view what, size_t pos, size_t need, size_t size) {
  return DataLossError(std::string(what) + ": needs bytes [" + std::to_string(pos) + ", " +
                       std::to_string(pos + need) + ") but the file has " + std::to_string(size) +
                       " (truncated or corrupt)");
}

bool Fits(size_t pos, size_t need, size_t size) { return pos <= size && need <= size - pos; }

}  // namespace

StatusOr<FlatTable> FlatTable::Root(std::span<const uint8_t> buffer) {
  if (buffer.size() < 8) return Truncated("FlatBuffer root offset", 0, 8, buffer.size());
  return At(buffer, Load<uint32_t>(buffer, 0), "root table");
}

StatusOr<FlatTable> FlatTable::At(std::span<const uint8_t> buffer, size_t pos,
                                  std::string_view what) {
  if (!Fits(pos, 4, buffer.size())) return Truncated(what, pos, 4, buffer.size());
  if (pos % 4 != 0) {
    return DataLossError(std::string(what) + ": table at misaligned offset " + std::to_string(pos));
  }
  const int64_t vtable = static_cast<int64_t>(pos) - Load<int32_t>(buffer, pos);
  if (vtable < 0 || !Fits(static_cast<size_t>(vtable), 4, buffer.size())) {
    return DataLossError(std::string(what) + ": vtable offset " + std::to_string(vtable) +
                         " lies outside the file");
  }
  const uint16_t vtable_size = Load<uint16_t>(buffer, vtable);
  const uint16_t table_size = Load<uint16_t>(buffer, vtable + 2);
  if (vtable_size < 4 || vtable_size % 2 != 0 || !Fits(vtable, vtable_size, buffer.size())) {
    return DataLossError(std::string(what) + ": bad vtable size " + std::to_string(vtable_size));
  }
  if (table_size < 4 || !Fits(pos, table_size, buffer.size())) {
    return DataLossError(std::string(what) + ": table of " + std::to_string(table_size) +
                         " bytes at offset " + std::to_string(pos) + " runs past the end");
  }
  return FlatTable(buffer, pos, static_cast<size_t>(vtable), vtable_size, table_size);
}

StatusOr<uint32_t> FlatTable::FieldOffset(int id, size_t field_size, std::string_view what) const {
  const size_t entry = 4 + 2 * static_cast<size_t>(id);
  if (entry + 2 > vtable_size_) return 0u;
  const uint16_t offset = Load<uint16_t>(buffer_, vtable_ + entry);
  if (offset == 0) return 0u;
  if (offset < 4 || offset + field_size > table_size_) {
    return DataLossError(std::string(what) + ": field offset " + std::to_string(offset) +
                         " outside its table of " + std::to_string(table_size_) + " bytes");
  }
  return static_cast<uint32_t>(offset);
}

bool FlatTable::Has(int id) const {
  StatusOr<uint32_t> offset = FieldOffset(id, 1, "");
  return offset.ok() && *offset != 0;
}

StatusOr<size_t> FlatTable::FollowOffset(int id, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(uint32_t offset, FieldOffset(id, 4, what));
  if (offset == 0) return size_t{0};
  const size_t field = pos_ + offset;
  const size_t target = field + Load<uint32_t>(buffer_, field);
  if (!Fits(target, 4, buffer_.size())) return Truncated(what, target, 4, buffer_.size());
  return target;
}

StatusOr<FlatTable> FlatTable::Table(int id, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(size_t target, FollowOffset(id, what));
  if (target == 0) return DataLossError(std::string(what) + " is missing");
  return At(buffer_, target, what);
}

StatusOr<FlatVector> FlatTable::VectorAt(size_t pos, size_t elem_size,
                                         std::string_view what) const {
  const uint32_t length = Load<uint32_t>(buffer_, pos);
  const uint64_t bytes = static_cast<uint64_t>(length) * elem_size;
  if (bytes > std::numeric_limits<size_t>::max() || !Fits(pos + 4, bytes, buffer_.size())) {
    return DataLossError(std::string(what) + ": vector of " + std::to_string(length) +
                         " elements at offset " + std::to_string(pos) +
                         " runs past the end of the " + std::to_string(buffer_.size()) +
                         "-byte file");
  }
  return FlatVector(buffer_.data() + pos + 4, length);
}

StatusOr<FlatVector> FlatTable::Vector(int id, size_t elem_size, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(size_t target, FollowOffset(id, what));
  if (target == 0) return FlatVector();
  return VectorAt(target, elem_size, what);
}

StatusOr<std::string> FlatTable::String(int id, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(FlatVector bytes, Vector(id, 1, what));
  return std::string(reinterpret_cast<const char*>(bytes.data()), bytes.size());
}

StatusOr<size_t> FlatTable::TableVectorSize(int id, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(FlatVector offsets, Vector(id, 4, what));
  return offsets.size();
}

StatusOr<FlatTable> FlatTable::TableVectorAt(int id, size_t i, std::string_view what) const {
  VNECT_ASSIGN_OR_RETURN(FlatVector offsets, Vector(id, 4, what));
  if (i >= offsets.size()) return OutOfRangeError(std::string(what) + ": index out of range");
  const size_t slot = static_cast<size_t>(offsets.data() - buffer_.data()) + 4 * i;
  return At(buffer_, slot + offsets.Get<uint32_t>(i), what);
}

}  // namespace vnect::infer
