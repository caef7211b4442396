// What the gather sweep (bond pass + particle gather) needs to know about the bond
// network, worked out once: where each bond's quantity lives in the per-thread ring, and which
// groups of four consecutive particles can run as vector lanes.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "dlsm/bond_network.hpp"

namespace dlsm {

struct GatherPlan {
  static constexpr int kLanes = 4;    ///< particles per vector group
  static constexpr int kChunk = 128;  ///< particles per bond pass + gather (a chunk's rows stay in cache)
  static constexpr int kMaxSlots = 255;  ///< most ring rows a slot byte can index

  /// Per bond: its row in the ring. Where the network has few distinct offsets j - i (at most
  /// kMaxSlots and twice the longest up-row; the built-in lattices have 9 in 3D, 4 in 2D) the
  /// row is the offset's index, so every bond in one direction shares a row and particles next
  /// to a surface still share slots with their neighbours (vector lanes); otherwise the bond's
  /// place in i's up-row.
  std::vector<std::uint8_t> ring_row;
  std::vector<std::uint8_t> slot;         ///< per half-bond: ring_row of its bond
  std::vector<std::uint8_t> up_lane;      ///< 1: i .. i + 3 share their up-row offsets j - i
  std::vector<std::uint8_t> gather_lane;  ///< 1: p .. p + 3 share offsets, rotation and slots
  int ring_len = 0;    ///< ring length: a power of two >= reach + kChunk + kLanes
  int ring_slots = 0;  ///< rows of the ring (distinct offsets, or the longest up-row)

  GatherPlan() = default;
  /// Requires fits(bn).
  explicit GatherPlan(const BondNetwork& bn);
  /// Whether the plan can describe bn: no particle has more than kMaxSlots bonds to
  /// higher-numbered ones (the built-in lattices have at most 9). Else the model keeps the
  /// scatter sweep.
  static bool fits(const BondNetwork& bn);
  std::size_t bytes() const {
    return ring_row.size() + slot.size() + up_lane.size() + gather_lane.size();
  }
  /// Doubles from one ring row to the next: one cache line more than the row, so the rows (a
  /// power of two long, 4 KiB or more) do not all fall on the same L1 cache sets. Measured:
  /// 2-7 % faster steps (3D central and 2D DLSM bench scenes, 2 threads) than rows packed end
  /// to end.
  int ring_stride() const { return ring_len + 8; }
  /// Doubles in one thread's ring of `per_bond` doubles per bond (1: g = F / r; D: the force).
  std::size_t ring_size(int per_bond) const {
    return static_cast<std::size_t>(ring_slots) * per_bond * ring_stride();
  }
};

/// The scatter sweep's order of p's bond forces as a rotation of p's CSR row (sorted by
/// neighbour): first the neighbours from p's block start on (the inner pass: lower, then upper
/// neighbours; then its own bonds into the next block), then those in the block below (the cross
/// pass from it). Sweep blocks span at least twice the reach (BondNetwork), so no particle has
/// bonds into both neighbouring blocks and the order of the two cross passes never matters.
/// Returns the first entry of the row at or above p's block start.
inline int block_start_entry(const std::int32_t* row, const std::int32_t* nbr, int p, int B) {
  const int bs = p / B * B;
  int k = row[p];
  while (k < row[p + 1] && nbr[k] < bs) ++k;
  return k;
}

}  // namespace dlsm
