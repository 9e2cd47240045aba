#pragma once
// Colours of the figures. Series colours follow matplotlib's "tab10" qualitative set, chosen to tell ten
// lines apart (and to look familiar next to the paper's matplotlib figures); past ten, colours repeat and the
// renderer switches the line style so series stay distinct.
#include <array>
#include <cstdint>

namespace vprbench::report::plots {

struct Rgb {
  std::uint8_t r, g, b;
};

inline constexpr std::array<Rgb, 10> kSeriesColours{{{31, 119, 180},
                                                     {255, 127, 14},
                                                     {44, 160, 44},
                                                     {214, 39, 40},
                                                     {148, 103, 189},
                                                     {140, 86, 75},
                                                     {227, 119, 194},
                                                     {127, 127, 127},
                                                     {188, 189, 34},
                                                     {23, 190, 207}}};

// Special colours for reference lines (chance diagonal, required frame rate); not series colours.
inline constexpr int kBlack = -1;
inline constexpr int kGrey = -2;

}  // namespace vprbench::report::plots
