#include "dlsm/gather_plan.hpp"

#include <algorithm>
#include <stdexcept>

#include "dlsm/errors.hpp"

namespace dlsm {

bool GatherPlan::fits(const BondNetwork& bn) {
  for (std::size_t i = 0; i < bn.n_particles(); ++i)
    if (bn.up[i + 1] - bn.up[i] > kMaxSlots) return false;
  return true;
}

GatherPlan::GatherPlan(const BondNetwork& bn) {
  const int n = static_cast<int>(bn.n_particles()), B = bn.block, L = kLanes;
  if (bn.n_blocks() > 1 && B < 2 * bn.reach)
    throw std::logic_error("sweep blocks narrower than twice the bond reach");
  // Ring rows by bond offset where few distinct offsets exist (at most twice the longest up-row,
  // so the ring stays small), else by place in the up-row.
  int longest = 1;
  for (int i = 0; i < n; ++i) longest = std::max(longest, bn.up[i + 1] - bn.up[i]);
  std::vector<int> offsets(bn.size());
  for (std::size_t b = 0; b < bn.size(); ++b) offsets[b] = bn.j[b] - bn.i[b];
  std::sort(offsets.begin(), offsets.end());
  offsets.erase(std::unique(offsets.begin(), offsets.end()), offsets.end());
  ring_row.resize(bn.size());
  if (offsets.size() <= static_cast<std::size_t>(std::min(kMaxSlots, 2 * longest))) {
    ring_slots = std::max<int>(1, static_cast<int>(offsets.size()));
    for (std::size_t b = 0; b < bn.size(); ++b) {
      const auto it = std::lower_bound(offsets.begin(), offsets.end(), bn.j[b] - bn.i[b]);
      ring_row[b] = static_cast<std::uint8_t>(it - offsets.begin());
    }
  } else {
    ring_slots = longest;
    if (ring_slots > kMaxSlots)
      throw_invalid("bonds of one particle to higher-numbered ones", ring_slots, "<= 255 (GatherPlan::fits)");
    for (int i = 0; i < n; ++i)
      for (int b = bn.up[i]; b < bn.up[i + 1]; ++b) ring_row[b] = static_cast<std::uint8_t>(b - bn.up[i]);
  }
  slot.resize(bn.nbr.size());
  for (std::size_t k = 0; k < bn.nbr.size(); ++k) slot[k] = ring_row[bn.bond[k]];
  // The ring holds the rows of every particle the gather of a chunk still needs.
  ring_len = L;
  while (ring_len < bn.reach + kChunk + L) ring_len *= 2;
  // Four lanes load or store ring rows o .. o + 3: contiguous unless they wrap.
  const auto no_wrap = [&](int o) { return (o & (ring_len - 1)) + L <= ring_len; };
  up_lane.assign(n, 0);
  for (int i = 0; i + L <= n; ++i) {
    const int b0 = bn.up[i], m = bn.up[i + 1] - b0;
    bool same = no_wrap(i);
    for (int t = 1; t < L && same; ++t) {
      same = bn.up[i + t + 1] - bn.up[i + t] == m;
      for (int s = 0; same && s < m; ++s) same = bn.j[bn.up[i + t] + s] - (i + t) == bn.j[b0 + s] - i;
    }
    up_lane[i] = same;
  }
  gather_lane.assign(n, 0);
  for (int p = 0; p + L <= n; ++p) {
    if (p / B != (p + L - 1) / B) continue;  // one block, so one rotation rule
    const int k0 = bn.row[p], len = bn.row[p + 1] - k0;
    const int rot = block_start_entry(bn.row.data(), bn.nbr.data(), p, B) - k0;
    bool same = true;
    for (int k = k0; k < k0 + len && same; ++k) same = no_wrap(std::min(p, bn.nbr[k]));
    for (int t = 1; t < L && same; ++t) {
      const int q = p + t, kq = bn.row[q];
      same = bn.row[q + 1] - kq == len && block_start_entry(bn.row.data(), bn.nbr.data(), q, B) - kq == rot;
      for (int k = 0; same && k < len; ++k)
        same = bn.nbr[kq + k] - q == bn.nbr[k0 + k] - p && slot[kq + k] == slot[k0 + k];
    }
    gather_lane[p] = same;
  }
}

}  // namespace dlsm
