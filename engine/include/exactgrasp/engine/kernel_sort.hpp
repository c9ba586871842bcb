// Sorting by a comparator made of a kernel's signs (the angular order, the β order, the runs).
//
// With exact signs the comparator is a strict weak order and std::sort is used. A tolerant
// kernel (doubles, with or without a zero band) may answer inconsistently on near-degenerate
// input: not transitive, or x < y and y < x within one band. std::sort's unguarded partition
// and insertion loops then run off the range (heap corruption: `enumerate --engine fast
// --tolerance 0` on a 60-contact near-circle set aborted). std::stable_sort only merges and
// inserts with guarded loops (each inner loop stops at the range's first element, against which
// it was compared already), so it stays in bounds for any comparator that answers the same
// question the same way, which every kernel does: the order is then some permutation, and the
// engine's proposals are re-tested as always.
#pragma once
#include <algorithm>

#include "exactgrasp/engine/sign_kernel.hpp"

namespace exactgrasp {

template <class K, class It, class Less>
void kernel_sort(It first, It last, Less less) {
  if constexpr (has_exact_signs<K>())
    std::sort(first, last, less);
  else
    std::stable_sort(first, last, less);
}

}  // namespace exactgrasp
