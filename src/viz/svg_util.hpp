#pragma once
// Internal helpers of the SVG writers: locale-free number formatting, XML escaping, nice
// axis steps and the shared palette. Not installed; only src/viz includes it.

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace linecrew::viz::detail {

/// `value` with exactly `decimals` decimals via std::to_chars (no locale), "-0.00" folded to
/// "0.00" and trailing zeros kept so output bytes are stable.
std::string num(double value, int decimals = 2);

/// `text` with &, <, >, " and ' replaced by XML entities and CR as `&#13;`; what XML 1.0
/// cannot carry (C0 controls other than tab / newline / CR, U+FFFE, U+FFFF, bytes that are not
/// UTF-8) replaced by U+FFFD, so the document is always well-formed.
std::string escape(std::string_view text);

/// Multiples of `step` in [t0, t1] (within 1e-9 steps), at most 2 × max_ticks + 2 of them and
/// strictly increasing: a bounded loop even where adding one step no longer changes a double.
std::vector<double> axis_ticks(double t0, double t1, double step, int max_ticks);

/// The smallest 1/2/5 × 10^k step so that `span` holds at most `max_ticks` steps.
double nice_step(double span, int max_ticks);

/// Tick step for a time axis: nice_step for short spans; minute-friendly steps (30 s, 1, 2, 5,
/// 10, 15, 30 min, 1 h, ...) when the span exceeds ten minutes, since labels are then mm:ss.
double time_step(double span, int max_ticks);

/// Time label: "12.5 s" style for short charts, "m:ss" / "h:mm:ss" when `clock` is set.
std::string time_label(double seconds, double step, bool clock);

/// Okabe–Ito colours (colour-blind friendly).
inline constexpr std::string_view kBlack = "#000000";
inline constexpr std::string_view kOrange = "#E69F00";
inline constexpr std::string_view kSkyBlue = "#56B4E9";
inline constexpr std::string_view kGreen = "#009E73";
inline constexpr std::string_view kYellow = "#F0E442";
inline constexpr std::string_view kBlue = "#0072B2";
inline constexpr std::string_view kVermillion = "#D55E00";
inline constexpr std::string_view kPurple = "#CC79A7";

/// Colour of the i-th per-UAV path (cycles through the palette).
std::string_view path_colour(std::size_t index);

/// Rough text width in pixels for a sans-serif font (about 0.6 em per character), used to
/// decide whether a label fits; deliberately pessimistic.
double text_width(std::string_view text, double font_size);

}  // namespace linecrew::viz::detail
