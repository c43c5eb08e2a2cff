//===- Operands.h - an instruction's operand list, inline up to four -----===//
//
// Every operation of rigc/Operations.def takes at most three operands, yet a
// std::vector put each instruction's list on the heap: every rebuilt body
// (most passes rebuild, passes/Rewriter.h) allocated and freed once per
// instruction, a quarter of compile time. Operands keeps up to kInline ids in
// the instruction itself and only a longer list (the IR parser reads what it
// is given; the verifier rejects a wrong arity) on the heap. It reads like
// the vector it replaces: size, [], range-for, push_back, ==, and converts
// from a std::vector or a braced list, so `b.op(Op::Add, {x, y})` is unchanged.
//
//===----------------------------------------------------------------------===//
#pragma once

#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <vector>

namespace rigc::ir {

using ValueId = uint32_t;

class Operands {
public:
  using value_type = ValueId;
  using iterator = ValueId *;
  using const_iterator = const ValueId *;
  static constexpr uint32_t kInline = 4;

  Operands() = default;
  Operands(std::initializer_list<ValueId> ids) { assign(ids.begin(), ids.size()); }
  Operands(const std::vector<ValueId> &ids) { assign(ids.data(), ids.size()); }
  Operands(const Operands &other) { assign(other.data(), other.size_); }
  Operands(Operands &&other) noexcept { take(other); }
  Operands &operator=(const Operands &other) {
    if (this != &other) {
      size_ = 0;
      assign(other.data(), other.size_);
    }
    return *this;
  }
  Operands &operator=(Operands &&other) noexcept {
    if (this != &other) {
      release();
      take(other);
    }
    return *this;
  }
  ~Operands() { release(); }

  uint32_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  ValueId *data() { return onHeap() ? heap_ : inline_; }
  const ValueId *data() const { return onHeap() ? heap_ : inline_; }
  ValueId *begin() { return data(); }
  ValueId *end() { return data() + size_; }
  const ValueId *begin() const { return data(); }
  const ValueId *end() const { return data() + size_; }
  ValueId &operator[](size_t i) { return data()[i]; }
  ValueId operator[](size_t i) const { return data()[i]; }
  ValueId front() const { return data()[0]; }
  ValueId back() const { return data()[size_ - 1]; }

  void push_back(ValueId id) {
    reserve(size_ + 1);
    data()[size_++] = id;
  }
  void clear() { size_ = 0; }

  friend bool operator==(const Operands &a, const Operands &b) {
    return std::equal(a.begin(), a.end(), b.begin(), b.end());
  }

private:
  uint32_t size_ = 0;
  uint32_t capacity_ = kInline;
  union {
    ValueId inline_[kInline];
    ValueId *heap_;
  };

  bool onHeap() const { return capacity_ > kInline; }
  void assign(const ValueId *ids, size_t count) {
    reserve(static_cast<uint32_t>(count));
    std::copy(ids, ids + count, data());
    size_ = static_cast<uint32_t>(count);
  }
  void reserve(uint32_t count) {
    if (count <= capacity_)
      return;
    const uint32_t capacity = std::max(count, 2 * capacity_);
    ValueId *grown = new ValueId[capacity];
    std::copy(begin(), end(), grown);
    release();
    heap_ = grown;
    capacity_ = capacity;
  }
  void release() {
    if (onHeap())
      delete[] heap_;
    capacity_ = kInline;
  }
  /// Moves `other`'s ids in (this holds none) and leaves it empty.
  void take(Operands &other) {
    size_ = other.size_;
    capacity_ = other.capacity_;
    if (other.onHeap())
      heap_ = other.heap_;
    else
      std::copy(other.inline_, other.inline_ + other.size_, inline_);
    other.size_ = 0;
    other.capacity_ = kInline;
  }
};

} // namespace rigc::ir
