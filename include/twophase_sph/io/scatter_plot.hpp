// Dependency-free scatter-plot rasteriser (viridis colouring, equal axis scaling,
// frame, colour bar, tiny 5x7 bitmap font for range labels). Host-only.
#pragma once

#include "twophase_sph/io/png_writer.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace twophase_sph::io {

/// Viridis colour map, t clamped to [0,1] (NaN maps to 0); piecewise linear through 9 anchors.
inline rgb8 viridis(double t) {
    static constexpr std::array<std::array<double, 3>, 9> anchors{{
        {68, 1, 84},    // #440154
        {71, 44, 122},  // #472c7a
        {59, 81, 139},  // #3b518b
        {44, 113, 142}, // #2c718e
        {33, 144, 141}, // #21908d
        {39, 173, 129}, // #27ad81
        {92, 200, 99},  // #5cc863
        {170, 220, 50}, // #aadc32
        {253, 231, 37}, // #fde725
    }};
    if (!(t > 0.0)) t = 0.0; // also catches NaN
    if (t > 1.0) t = 1.0;
    const double s = t * static_cast<double>(anchors.size() - 1);
    const auto i = std::min(static_cast<std::size_t>(s), anchors.size() - 2);
    const double f = s - static_cast<double>(i);
    auto mix = [&](int k) {
        const double v = anchors[i][static_cast<std::size_t>(k)] * (1.0 - f) +
                         anchors[i + 1][static_cast<std::size_t>(k)] * f;
        return static_cast<std::uint8_t>(std::lround(std::clamp(v, 0.0, 255.0)));
    };
    return rgb8{mix(0), mix(1), mix(2)};
}

/// Plot options. A range whose min == max (the default) is computed from the finite data.
struct scatter_plot_options {
    int width = 900;
    int height = 500;
    double x_min = 0.0, x_max = 0.0;
    double y_min = 0.0, y_max = 0.0;
    double value_min = 0.0, value_max = 0.0;
    int marker_radius = 1; ///< 0 draws single pixels, r > 0 filled discs of radius r
    bool equal_axes = true; ///< one scale for both axes (particle pictures); false: a graph filling the frame
    bool colour_bar = true; ///< false: no colour bar (a graph whose colour carries no value)
    std::string title;     ///< drawn in upper case; characters without a glyph are left blank
    rgb8 background{255, 255, 255};
    rgb8 foreground{0, 0, 0};
};

namespace detail {

/// 5x7 glyph: 7 rows, top to bottom, bit 4 = leftmost column. Returns nullptr if unknown.
inline const std::uint8_t* glyph5x7(char c) noexcept {
    struct entry { char c; std::uint8_t rows[7]; };
    static constexpr entry font[] = {
        {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}}, {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
        {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}}, {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
        {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}}, {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
        {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}}, {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
        {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}}, {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
        {'.', {0x00, 0x00, 0x00, 0x00, 0x00, 0x0C, 0x0C}}, {'-', {0x00, 0x00, 0x00, 0x1F, 0x00, 0x00, 0x00}},
        {'+', {0x00, 0x04, 0x04, 0x1F, 0x04, 0x04, 0x00}}, {'e', {0x00, 0x00, 0x0E, 0x11, 0x1F, 0x10, 0x0E}},
        {':', {0x00, 0x0C, 0x0C, 0x00, 0x0C, 0x0C, 0x00}}, {'=', {0x00, 0x00, 0x1F, 0x00, 0x1F, 0x00, 0x00}},
        {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}}, {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
        {'/', {0x00, 0x01, 0x02, 0x04, 0x08, 0x10, 0x00}}, {',', {0x00, 0x00, 0x00, 0x00, 0x0C, 0x04, 0x08}},
        {'_', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x1F}}, {' ', {0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00}},
        {'A', {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}}, {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
        {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}}, {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
        {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}}, {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
        {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}}, {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
        {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}}, {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
        {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}}, {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
        {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}}, {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
        {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
        {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}}, {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
        {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}}, {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
        {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}}, {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
        {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}}, {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
        {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}}, {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    };
    for (const auto& e : font)
        if (e.c == c) return e.rows;
    return nullptr;
}

inline constexpr int glyph_advance = 6; // 5 columns + 1 spacing

inline int text_width(std::string_view s, int scale) noexcept {
    return s.empty() ? 0 : (static_cast<int>(s.size()) * glyph_advance - 1) * scale;
}

/// Draws text with its top-left corner at (x, y); unknown characters are left blank.
inline void draw_text(image& img, int x, int y, std::string_view s, rgb8 c, int scale = 1) {
    for (char ch : s) {
        if (const std::uint8_t* g = glyph5x7(ch)) {
            for (int row = 0; row < 7; ++row)
                for (int col = 0; col < 5; ++col)
                    if (g[row] & (0x10u >> col))
                        img.fill_rect(x + col * scale, y + row * scale, x + col * scale + scale - 1,
                                      y + row * scale + scale - 1, c);
        }
        x += glyph_advance * scale;
    }
}

inline std::string format_number(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.4g", v);
    return buf;
}

/// Range from options, or from finite data when lo == hi; degenerate ranges are widened.
inline std::pair<double, double> resolve_range(double lo, double hi, std::span<const double> data) {
    if (lo == hi || !std::isfinite(lo) || !std::isfinite(hi)) {
        lo = std::numeric_limits<double>::infinity();
        hi = -lo;
        for (double d : data)
            if (std::isfinite(d)) { lo = std::min(lo, d); hi = std::max(hi, d); }
        if (lo > hi) { lo = 0.0; hi = 1.0; } // no finite data
    }
    if (lo > hi) std::swap(lo, hi);
    if (lo == hi) {
        const double pad = lo == 0.0 ? 0.5 : 0.5 * std::abs(lo);
        lo -= pad;
        hi += pad;
    }
    return {lo, hi};
}

} // namespace detail

/// Rasterises a coloured scatter plot with equal x/y scaling, a frame, range labels and a
/// vertical viridis colour bar. Points with non-finite coordinates are skipped; markers are
/// clipped to the frame. Throws std::invalid_argument for empty/mismatched spans or bad sizes.
inline image scatter_plot(std::span<const double> x, std::span<const double> y, std::span<const double> value,
                          const scatter_plot_options& opt = {}) {
    if (x.size() != y.size() || x.size() != value.size()) {
        throw std::invalid_argument("twophase_sph::io::scatter_plot: span lengths differ (x=" +
                                    std::to_string(x.size()) + ", y=" + std::to_string(y.size()) +
                                    ", value=" + std::to_string(value.size()) + ")");
    }
    if (x.empty()) throw std::invalid_argument("twophase_sph::io::scatter_plot: no points (empty spans)");
    if (opt.width <= 0 || opt.height <= 0) {
        throw std::invalid_argument("twophase_sph::io::scatter_plot: image size must be positive (got " +
                                    std::to_string(opt.width) + "x" + std::to_string(opt.height) + ")");
    }
    if (opt.marker_radius < 0) {
        throw std::invalid_argument("twophase_sph::io::scatter_plot: marker_radius must be >= 0");
    }

    constexpr int margin_left = 70, margin_right = 110, margin_top = 30, margin_bottom = 30;
    const int avail_w = opt.width - margin_left - margin_right;
    const int avail_h = opt.height - margin_top - margin_bottom;
    if (avail_w < 8 || avail_h < 8) {
        throw std::invalid_argument("twophase_sph::io::scatter_plot: image " + std::to_string(opt.width) + "x" +
                                    std::to_string(opt.height) + " too small for margins (need at least " +
                                    std::to_string(margin_left + margin_right + 8) + "x" +
                                    std::to_string(margin_top + margin_bottom + 8) + ")");
    }

    const auto [xmin, xmax] = detail::resolve_range(opt.x_min, opt.x_max, x);
    const auto [ymin, ymax] = detail::resolve_range(opt.y_min, opt.y_max, y);
    const auto [vmin, vmax] = detail::resolve_range(opt.value_min, opt.value_max, value);

    // Equal axis scaling (one pixel per `1/scale` data units in both directions), or a graph.
    const double scale_x0 = static_cast<double>(avail_w - 1) / (xmax - xmin);
    const double scale_y0 = static_cast<double>(avail_h - 1) / (ymax - ymin);
    const double scale_x = opt.equal_axes ? std::min(scale_x0, scale_y0) : scale_x0;
    const double scale_y = opt.equal_axes ? scale_x : scale_y0;
    const int frame_w = std::max(1, static_cast<int>(std::lround((xmax - xmin) * scale_x)));
    const int frame_h = std::max(1, static_cast<int>(std::lround((ymax - ymin) * scale_y)));
    const int fx0 = margin_left + (avail_w - 1 - frame_w) / 2;
    const int fy0 = margin_top + (avail_h - 1 - frame_h) / 2;
    const int fx1 = fx0 + frame_w;
    const int fy1 = fy0 + frame_h;

    image img(opt.width, opt.height, opt.background);
    const rgb8 fg = opt.foreground;

    // Markers (clipped to the interior of the frame).
    const int r = opt.marker_radius;
    for (std::size_t i = 0; i < x.size(); ++i) {
        if (!std::isfinite(x[i]) || !std::isfinite(y[i])) continue;
        const double px = fx0 + (x[i] - xmin) * scale_x;
        const double py = fy1 - (y[i] - ymin) * scale_y;
        if (px < fx0 - r - 1 || px > fx1 + r + 1 || py < fy0 - r - 1 || py > fy1 + r + 1) continue;
        const int cx = static_cast<int>(std::lround(px));
        const int cy = static_cast<int>(std::lround(py));
        const rgb8 c = viridis((value[i] - vmin) / (vmax - vmin));
        for (int dy = -r; dy <= r; ++dy)
            for (int dx = -r; dx <= r; ++dx) {
                if (dx * dx + dy * dy > r * r + r) continue; // slightly rounded disc
                const int qx = cx + dx, qy = cy + dy;
                if (qx > fx0 && qx < fx1 && qy > fy0 && qy < fy1) img.set(qx, qy, c);
            }
    }

    // Frame with corner ticks and range labels.
    img.draw_line(fx0, fy0, fx1, fy0, fg);
    img.draw_line(fx1, fy0, fx1, fy1, fg);
    img.draw_line(fx1, fy1, fx0, fy1, fg);
    img.draw_line(fx0, fy1, fx0, fy0, fg);
    img.draw_line(fx0, fy1, fx0, fy1 + 4, fg);
    img.draw_line(fx1, fy1, fx1, fy1 + 4, fg);
    img.draw_line(fx0 - 4, fy1, fx0, fy1, fg);
    img.draw_line(fx0 - 4, fy0, fx0, fy0, fg);
    const std::string sxmin = detail::format_number(xmin), sxmax = detail::format_number(xmax);
    const std::string symin = detail::format_number(ymin), symax = detail::format_number(ymax);
    detail::draw_text(img, fx0 - detail::text_width(sxmin, 1) / 2, fy1 + 7, sxmin, fg);
    detail::draw_text(img, fx1 - detail::text_width(sxmax, 1) / 2, fy1 + 7, sxmax, fg);
    detail::draw_text(img, fx0 - 7 - detail::text_width(symin, 1), fy1 - 3, symin, fg);
    detail::draw_text(img, fx0 - 7 - detail::text_width(symax, 1), fy0 - 3, symax, fg);

    // Vertical colour bar right of the frame: vmax at the top, vmin at the bottom.
    if (opt.colour_bar) {
    const int bar_h = std::clamp(frame_h, std::min(avail_h - 1, 100), avail_h - 1);
    const int by0 = std::clamp((fy0 + fy1) / 2 - bar_h / 2, margin_top, margin_top + avail_h - 1 - bar_h);
    const int by1 = by0 + bar_h;
    const int bx0 = fx1 + 20, bx1 = bx0 + 16;
    for (int yy = by0 + 1; yy < by1; ++yy) {
        const double t = static_cast<double>(by1 - yy) / static_cast<double>(bar_h);
        img.fill_rect(bx0 + 1, yy, bx1 - 1, yy, viridis(t));
    }
    img.draw_line(bx0, by0, bx1, by0, fg);
    img.draw_line(bx1, by0, bx1, by1, fg);
    img.draw_line(bx1, by1, bx0, by1, fg);
    img.draw_line(bx0, by1, bx0, by0, fg);
    img.draw_line(bx1, by0, bx1 + 4, by0, fg);
    img.draw_line(bx1, by1, bx1 + 4, by1, fg);
    detail::draw_text(img, bx1 + 7, by0 - 3, detail::format_number(vmax), fg);
    detail::draw_text(img, bx1 + 7, by1 - 3, detail::format_number(vmin), fg);
    }

    // Title (upper-cased, scale 2 if it fits), centred above the frame.
    if (!opt.title.empty()) {
        std::string t = opt.title;
        for (char& ch : t) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
        const int s = detail::text_width(t, 2) <= opt.width - 4 ? 2 : 1;
        const int tx = std::max(2, (fx0 + fx1) / 2 - detail::text_width(t, s) / 2);
        detail::draw_text(img, tx, std::max(1, (margin_top - 7 * s) / 2), t, fg, s);
    }
    return img;
}

} // namespace twophase_sph::io
