//===- FastProgram.h - a loaded rig translated once into linear register code ===//
//
// The .rigb keeps the talk's compact prefix encoding, which is small to ship
// but slow to interpret: every node is decoded, dispatched and recursed into on
// every frame. A FastProgram is what the runtime makes of a verified Program
// once, at load time: every expression's tree becomes a straight run of
// pre-decoded three-address instructions over one float array, the *frame*:
//
//     frame[0 .. plugCount)                  the channels, exactly as Program uses them
//     frame[plugCount .. plugCount+k)        the rig's constants (each distinct bit pattern once)
//     frame[.. frameSize)                    temporaries, reused from one expression to the next
//
// so an operand is just an index, whatever it names. The last instruction of
// an expression writes its output channel directly. Selects become branch-free
// (both sides are computed; the operations have no side effects, so the value
// is the one the lazy recursive VM computes). Every instruction computes its
// operation with rigc/OpSemantics.h, so a FastProgram gives the plain VMs'
// results bit for bit; test/unit/runtime/FastProgramTest.cpp checks that.
//
// Pure-affine expressions (one chain of up to 4 terms) are evaluated in
// groups: a tight loop per dependency level and term count instead of one
// dispatch each (see runtime/src/FastProgram.cpp); a compare-and-select of two
// such chains of one term count is one record of a select-arms group, which
// evaluates the chosen arm only.
//
// Batch: the same code runs on a block of W characters sharing the rig, laid
// out lane-interleaved ("AoSoA"): channel p of character l of the block lives
// at block[p*W + l]; the block holds channels only (the constants are the
// program's, the temporaries live on the call's stack). W is 8 where the CPU
// has AVX2 and 4 (SSE2, or the target's 128-bit vectors) otherwise, chosen at
// run time (batchWidth()); add, sub, mul, div, madd, min, max, clamp, abs,
// neg, the logic, compares and selects run as vector instructions, which
// round exactly like the scalar ones, and every other operation (sin, pow,
// fmod, ...) runs per lane through OpSemantics.h, so each lane gives the
// scalar result bit for bit. Selects are branch-free.
//
// A FastProgram is immutable and may be shared by threads; evaluation does not
// allocate and keeps no state outside the frame it is given.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "rigc/Program.h"

#include <cstdint>
#include <span>
#include <vector>

namespace rigc {

class FastProgram {
public:
  FastProgram() = default;
  /// Translates a loaded (so verified) program. Never fails.
  explicit FastProgram(const Program &program);

  uint32_t plugCount() const { return plugCount_; }
  /// Floats in one frame: channels, then constants, then temporaries.
  uint32_t frameSize() const { return frameSize_; }
  uint32_t instructionCount() const { return static_cast<uint32_t>(code_.size()); }

  /// Writes the constants and every expression's init value (into its output
  /// channel, as Program::initializeChannels) into `frame`; input channels are
  /// left alone. Call it once per frame buffer, or before every evaluation if
  /// the caller may overwrite frame[plugCount..).
  void initializeFrame(std::span<float> frame) const;
  /// Evaluates every expression in dependency order on frame[0..plugCount).
  /// Precondition: frame.size() >= frameSize() and initializeFrame was called.
  void evaluate(std::span<float> frame) const;

  /// Lanes per batch block on this CPU: 8 (AVX2), 4 (SSE2, or the target's
  /// 128-bit vectors elsewhere); 0 with a compiler lacking GCC/Clang vector
  /// extensions (then use evaluate per character).
  static unsigned batchWidth();
  /// True when evaluateBlock can run `width` lanes here (4, and 8 with AVX2).
  /// Tests use it to run every width the machine has.
  static bool supportsBatchWidth(unsigned width);
  /// Writes every expression's init value into its output channel, in every
  /// lane of a block of `width` characters; inputs are left alone.
  void initializeBlock(std::span<float> block, unsigned width) const;
  /// Evaluates `width` characters at once (width must be supported).
  /// block.size() >= plugCount() * width; channel p of lane l is
  /// block[p * width + l].
  void evaluateBlock(std::span<float> block, unsigned width) const;

  /// Copies one character's channels into lane `lane` of a block, and back.
  void packLane(std::span<const float> channels, std::span<float> block, unsigned width,
                unsigned lane) const;
  void unpackLane(std::span<const float> block, unsigned width, unsigned lane,
                  std::span<float> channels) const;

  /// An affine chain (op Affine): `termCount` (x, k) operand pairs of
  /// terms_ from `firstTerm`, summed onto the operand `start` unless that is
  /// ~0u (runtime/src/FastProgram.cpp gives the order).
  struct Chain {
    uint32_t start, firstTerm, termCount;
  };
  /// A group of pure-affine expressions (op Group; the scalar code's G1..G4C
  /// name its terms and constant in the opcode, and its groups all have a
  /// start, -0.0 for members without one): `records` records of
  /// groups_ from `firstRecord`, each (output, [start], x1, k1, ..., xN, kN)
  /// with N = `terms`, the start there when `hasStart`, and with `constant`
  /// every k and the start the constant's float bits, not an operand.
  struct AffineGroup {
    uint32_t terms, hasStart, firstRecord, records, constant;
  };
  /// A group of compare-and-selects of one comparison (op SelGroup, the
  /// comparison's opcode in `compare`): `records` records of groups_ from
  /// `firstRecord`, each (output, lhs, rhs, then, else).
  struct SelectGroup {
    uint32_t compare, firstRecord, records;
  };
  /// A group of compare-and-selects of one comparison whose arms are affine
  /// chains of `terms` terms with constant coefficients (op SelArms; the
  /// scalar code's SA1..SA4): `records` records of groups_ from
  /// `firstRecord`, each (output, lhs, rhs, then arm, else arm), an arm
  /// (start, x1, k1, ..., xN, kN) with the start and every k a constant's
  /// float bits (-0.0 for an arm without a start). Only the chosen arm runs.
  struct ArmsGroup {
    uint32_t compare, terms, firstRecord, records;
  };
  /// One instruction: its op (an Opcode of runtime/src/FastCode.h) says which
  /// payload it has. An operation: dst = op(src[0], src[1], ...), operands
  /// frame indices; the others write their own outputs (dst unused by groups).
  struct Instruction {
    uint8_t op;
    uint8_t pad[3];
    uint32_t dst;
    union {
      uint32_t src[5];
      Chain chain;
      AffineGroup group;
      SelectGroup selects;
      ArmsGroup arms;
    };
  };
  /// Affine chains dispatched on their own, group instructions, and the
  /// expressions those groups evaluate (for benchmarks and tests).
  uint32_t affineChainCount() const;
  uint32_t groupCount() const;
  uint32_t groupedExpressionCount() const { return groupedExpressions_; }

private:
  uint32_t plugCount_ = 0, frameSize_ = 0;
  std::vector<Instruction> code_;           ///< ends with a Halt
  std::vector<uint32_t> terms_;             ///< affine chains' (x, k) operand pairs
  std::vector<uint32_t> groups_;            ///< group records (see AffineGroup, SelectGroup)
  std::vector<float> tables_;               ///< curve tables; a curve's src[1] is an offset
  // The same code for the batch kernel, operands as (base << 30 | index).
  std::vector<Instruction> batchCode_;
  std::vector<uint32_t> batchTerms_, batchGroups_;
  std::vector<float> broadcast4_, broadcast8_; ///< each constant 4 / 8 times
  uint32_t groupedExpressions_ = 0;
  std::vector<float> constants_;           ///< frame[plugCount_ + k]
  std::vector<uint32_t> initPlugs_;        ///< outputs and their init values
  std::vector<float> initValues_;
};

} // namespace rigc
