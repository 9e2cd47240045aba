#pragma once
// Kendall's tau-b between two score vectors (or rankings) over the same items, used for rank stability:
// how much the technique ranking at one tolerance agrees with the ranking at the given ground truth.
//
// Over all pairs i < j, with sx = sign(x_i - x_j) and sy = sign(y_i - y_j):
//   n_c = #pairs with sx * sy > 0 (concordant), n_d = #pairs with sx * sy < 0 (discordant),
//   n_0 = n (n - 1) / 2, n_1 = #pairs with sx = 0 (tied in x), n_2 = #pairs with sy = 0 (tied in y),
//   tau_b = (n_c - n_d) / sqrt((n_0 - n_1) (n_0 - n_2)).
// This is scipy.stats.kendalltau's default (variant "b"). O(n^2), meant for a few hundred items (techniques).
#include <span>

namespace vprbench::stats {

// Throws vprbench::Error when the lengths differ, when there are fewer than 2 items, or when a value is NaN.
// Returns NaN when x or y is all tied (a denominator factor is 0: tau-b is undefined there, as in scipy).
double kendall_tau_b(std::span<const double> x, std::span<const double> y);

}  // namespace vprbench::stats
