// Tests for twophase_sph::io::write_png / image / scatter_plot.
// The PNG is read back with an independent minimal parser (bitwise CRC-32, own Adler-32,
// stored-block inflate) so the writer's own checksum code is not trusted by the test.
#include "catch_compat.hpp"

#include "twophase_sph/io/png_writer.hpp"
#include "twophase_sph/io/scatter_plot.hpp"

#include <cerrno>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace test_png_writer {  // a test group compiles its sources as one unit

namespace {

namespace fs = std::filesystem;
using twophase_sph::io::image;
using twophase_sph::io::rgb8;

std::uint32_t bitwise_crc32(const std::uint8_t* p, std::size_t n) {
    std::uint32_t c = 0xFFFFFFFFu;
    for (std::size_t i = 0; i < n; ++i) {
        c ^= p[i];
        for (int k = 0; k < 8; ++k) c = (c >> 1) ^ (0xEDB88320u & (0u - (c & 1u)));
    }
    return ~c;
}

std::uint32_t simple_adler32(const std::vector<std::uint8_t>& d) {
    std::uint64_t a = 1, b = 0;
    for (std::uint8_t v : d) {
        a = (a + v) % 65521u;
        b = (b + a) % 65521u;
    }
    return static_cast<std::uint32_t>((b << 16) | a);
}

std::uint32_t be32(const std::vector<std::uint8_t>& d, std::size_t at) {
    REQUIRE(at + 4 <= d.size());
    return (std::uint32_t{d[at]} << 24) | (std::uint32_t{d[at + 1]} << 16) | (std::uint32_t{d[at + 2]} << 8) |
           std::uint32_t{d[at + 3]};
}

struct decoded_png {
    std::uint32_t width = 0, height = 0;
    std::vector<rgb8> pixels;
    std::vector<std::string> chunk_types;
    int stored_blocks = 0;
};

std::vector<std::uint8_t> read_all(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    REQUIRE(in.good());
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

decoded_png decode_png(const fs::path& p) {
    const std::vector<std::uint8_t> f = read_all(p);
    decoded_png out;
    static const std::uint8_t sig[8] = {0x89, 0x50, 0x4E, 0x47, 0x0D, 0x0A, 0x1A, 0x0A};
    REQUIRE(f.size() >= 8);
    for (int i = 0; i < 8; ++i) REQUIRE(f[static_cast<std::size_t>(i)] == sig[i]);

    std::vector<std::uint8_t> idat;
    std::size_t pos = 8;
    bool seen_iend = false;
    while (pos < f.size()) {
        REQUIRE_FALSE(seen_iend); // nothing may follow IEND
        const std::uint32_t len = be32(f, pos);
        REQUIRE(pos + 12 + len <= f.size());
        const std::string type(f.begin() + static_cast<std::ptrdiff_t>(pos + 4),
                               f.begin() + static_cast<std::ptrdiff_t>(pos + 8));
        out.chunk_types.push_back(type);
        const std::uint32_t stored_crc = be32(f, pos + 8 + len);
        CHECK(stored_crc == bitwise_crc32(f.data() + pos + 4, 4 + len));
        const std::uint8_t* data = f.data() + pos + 8;
        if (type == "IHDR") {
            REQUIRE(len == 13);
            out.width = be32(f, pos + 8);
            out.height = be32(f, pos + 12);
            CHECK(data[8] == 8);  // bit depth
            CHECK(data[9] == 2);  // colour type RGB
            CHECK(data[10] == 0); // compression
            CHECK(data[11] == 0); // filter method
            CHECK(data[12] == 0); // interlace
        } else if (type == "IDAT") {
            idat.insert(idat.end(), data, data + len);
        } else if (type == "IEND") {
            CHECK(len == 0);
            seen_iend = true;
        }
        pos += 12 + len;
    }
    REQUIRE(seen_iend);
    REQUIRE(!out.chunk_types.empty());
    CHECK(out.chunk_types.front() == "IHDR");

    // zlib header
    REQUIRE(idat.size() >= 6);
    CHECK((idat[0] & 0x0F) == 8);                      // CM = deflate
    CHECK((idat[0] >> 4) <= 7);                        // window <= 32K
    CHECK(((idat[0] << 8) | idat[1]) % 31 == 0);       // FCHECK
    CHECK((idat[1] & 0x20) == 0);                      // no preset dictionary
    // stored deflate blocks only (byte aligned)
    std::vector<std::uint8_t> raw;
    std::size_t z = 2;
    for (;;) {
        REQUIRE(z + 5 <= idat.size());
        const std::uint8_t hdr = idat[z];
        REQUIRE(((hdr >> 1) & 3) == 0); // BTYPE 00
        const std::uint32_t blen = idat[z + 1] | (std::uint32_t{idat[z + 2]} << 8);
        const std::uint32_t nlen = idat[z + 3] | (std::uint32_t{idat[z + 4]} << 8);
        REQUIRE((blen ^ 0xFFFFu) == nlen);
        z += 5;
        REQUIRE(z + blen <= idat.size());
        raw.insert(raw.end(), idat.begin() + static_cast<std::ptrdiff_t>(z),
                   idat.begin() + static_cast<std::ptrdiff_t>(z + blen));
        z += blen;
        ++out.stored_blocks;
        if (hdr & 1) break;
    }
    REQUIRE(z + 4 == idat.size());
    CHECK(be32(idat, z) == simple_adler32(raw));

    const std::size_t stride = 1 + 3 * std::size_t{out.width};
    REQUIRE(raw.size() == stride * out.height);
    out.pixels.reserve(std::size_t{out.width} * out.height);
    for (std::size_t yy = 0; yy < out.height; ++yy) {
        REQUIRE(raw[yy * stride] == 0); // filter type None
        for (std::size_t xx = 0; xx < out.width; ++xx) {
            const std::size_t o = yy * stride + 1 + 3 * xx;
            out.pixels.push_back(rgb8{raw[o], raw[o + 1], raw[o + 2]});
        }
    }
    return out;
}

struct temp_dir {
    fs::path path;
    temp_dir() {
        std::random_device rd;
        path = fs::temp_directory_path() / ("twophase_sph_png_test_" + std::to_string(rd()) + "_" +
                                            std::to_string(rd()));
        fs::create_directories(path);
    }
    ~temp_dir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    temp_dir(const temp_dir&) = delete;
    temp_dir& operator=(const temp_dir&) = delete;
};

rgb8 pattern(int x, int y) {
    return rgb8{static_cast<std::uint8_t>(x * 37 + y * 11), static_cast<std::uint8_t>(x * 5 ^ y * 91),
                static_cast<std::uint8_t>(255 - x - 3 * y)};
}

void check_roundtrip(int w, int h, int expected_blocks) {
    temp_dir dir;
    image img(w, h, rgb8{0, 0, 0});
    for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx) img.set(xx, yy, pattern(xx, yy));
    const fs::path file = dir.path / "img.png";
    twophase_sph::io::write_png(file, img);
    CHECK_FALSE(fs::exists(dir.path / "img.png.tmp"));
    const decoded_png d = decode_png(file);
    REQUIRE(d.width == static_cast<std::uint32_t>(w));
    REQUIRE(d.height == static_cast<std::uint32_t>(h));
    CHECK(d.stored_blocks == expected_blocks);
    std::size_t mismatches = 0;
    for (int yy = 0; yy < h; ++yy)
        for (int xx = 0; xx < w; ++xx)
            if (!(d.pixels[static_cast<std::size_t>(yy * w + xx)] == pattern(xx, yy))) ++mismatches;
    CHECK(mismatches == 0);
}

} // namespace

TEST_CASE("png_writer: checksums match reference values", "[io][png]") {
    const std::string s = "123456789";
    const auto* p = reinterpret_cast<const std::uint8_t*>(s.data());
    CHECK(twophase_sph::io::detail::crc32_update(0, p, s.size()) == 0xCBF43926u);
    CHECK(bitwise_crc32(p, s.size()) == 0xCBF43926u);
    const std::string w = "Wikipedia";
    CHECK(twophase_sph::io::detail::adler32(reinterpret_cast<const std::uint8_t*>(w.data()), w.size()) ==
          0x11E60398u);
    std::vector<std::uint8_t> big(200000);
    for (std::size_t i = 0; i < big.size(); ++i) big[i] = static_cast<std::uint8_t>(255 - i % 7);
    CHECK(twophase_sph::io::detail::adler32(big.data(), big.size()) == simple_adler32(big));
}

TEST_CASE("png_writer: image primitives", "[io][png]") {
    image img(10, 6, rgb8{1, 2, 3});
    CHECK(img.width() == 10);
    CHECK(img.height() == 6);
    CHECK(img.at(9, 5) == rgb8{1, 2, 3});
    img.set(-1, 0, rgb8{9, 9, 9}); // ignored
    img.set(10, 0, rgb8{9, 9, 9});
    img.set(0, 6, rgb8{9, 9, 9});
    img.set(3, 4, rgb8{7, 8, 9});
    CHECK(img.at(3, 4) == rgb8{7, 8, 9});
    REQUIRE_THROWS_AS(img.at(10, 0), std::out_of_range);
    REQUIRE_THROWS_AS(image(0, 5, rgb8{}), std::invalid_argument);

    SECTION("fill_rect is inclusive and clipped") {
        img.fill_rect(8, 4, 20, 2, rgb8{0, 255, 0});
        CHECK(img.at(8, 2) == rgb8{0, 255, 0});
        CHECK(img.at(9, 4) == rgb8{0, 255, 0});
        CHECK(img.at(7, 3) == rgb8{1, 2, 3});
        CHECK(img.at(8, 5) == rgb8{1, 2, 3});
    }
    SECTION("draw_line hits both end points and is contiguous") {
        const rgb8 red{255, 0, 0};
        img.draw_line(0, 0, 9, 3, red);
        CHECK(img.at(0, 0) == red);
        CHECK(img.at(9, 3) == red);
        for (int xx = 0; xx < 10; ++xx) {
            int count = 0;
            for (int yy = 0; yy < 6; ++yy) count += img.at(xx, yy) == red ? 1 : 0;
            CHECK(count == 1); // x-major line: exactly one pixel per column
        }
        img.draw_line(2, 5, 2, -100, red); // clipped vertical line
        for (int yy = 0; yy < 6; ++yy) CHECK(img.at(2, yy) == red);
    }
}

TEST_CASE("png_writer: round trip through an independent decoder", "[io][png]") {
    SECTION("small image with known pixels") {
        temp_dir dir;
        image img(3, 2, rgb8{10, 20, 30});
        img.set(0, 0, rgb8{255, 0, 0});
        img.set(1, 0, rgb8{0, 255, 0});
        img.set(2, 1, rgb8{0, 0, 255});
        const fs::path file = dir.path / "small.png";
        twophase_sph::io::write_png(file, img);
        const decoded_png d = decode_png(file);
        REQUIRE(d.width == 3);
        REQUIRE(d.height == 2);
        CHECK(d.stored_blocks == 1);
        REQUIRE(d.chunk_types.size() == 3);
        CHECK(d.chunk_types[1] == "IDAT");
        CHECK(d.chunk_types[2] == "IEND");
        const std::vector<rgb8> expected = {{255, 0, 0}, {0, 255, 0}, {10, 20, 30},
                                            {10, 20, 30}, {10, 20, 30}, {0, 0, 255}};
        REQUIRE(d.pixels.size() == expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) CHECK(d.pixels[i] == expected[i]);
    }
    SECTION("1x1 image") { check_roundtrip(1, 1, 1); }
    SECTION("exactly one full stored block (428x51 -> 65535 bytes)") { check_roundtrip(428, 51, 1); }
    SECTION("just over one block (28x772 -> 65620 bytes)") { check_roundtrip(28, 772, 2); }
    SECTION("several blocks") { check_roundtrip(300, 250, 4); } // 250*901 = 225250 bytes
}

TEST_CASE("png_writer: overwrites an existing file atomically", "[io][png]") {
    temp_dir dir;
    const fs::path file = dir.path / "out.png";
    twophase_sph::io::write_png(file, image(4, 4, rgb8{1, 1, 1}));
    twophase_sph::io::write_png(file, image(5, 2, rgb8{200, 100, 50}));
    const decoded_png d = decode_png(file);
    CHECK(d.width == 5);
    CHECK(d.height == 2);
    for (const rgb8& c : d.pixels) CHECK(c == rgb8{200, 100, 50});
    CHECK_FALSE(fs::exists(dir.path / "out.png.tmp"));
}

TEST_CASE("png_writer: failure names the path", "[io][png]") {
    temp_dir dir;
    const fs::path file = dir.path / "does_not_exist" / "sub" / "x.png";
    REQUIRE_THROWS_AS(twophase_sph::io::write_png(file, image(2, 2, rgb8{})), std::runtime_error);
    std::string msg;
    try {
        twophase_sph::io::write_png(file, image(2, 2, rgb8{}));
    } catch (const std::runtime_error& e) {
        msg = e.what();
    }
    INFO("message: " << msg);
    CHECK(msg.find((dir.path / "does_not_exist" / "sub").string()) != std::string::npos);
    CHECK(msg.find("x.png") != std::string::npos);
    CHECK(msg.find(std::generic_category().message(ENOENT)) != std::string::npos);
    CHECK_FALSE(fs::exists(file));
}

TEST_CASE("scatter_plot: viridis colour map", "[io][plot]") {
    using twophase_sph::io::viridis;
    CHECK(viridis(0.0) == rgb8{68, 1, 84});
    CHECK(viridis(1.0) == rgb8{253, 231, 37});
    CHECK(viridis(-3.0) == viridis(0.0));
    CHECK(viridis(7.0) == viridis(1.0));
    CHECK(viridis(std::numeric_limits<double>::quiet_NaN()) == viridis(0.0));
    CHECK(viridis(0.5) == rgb8{33, 144, 141});
    // green channel increases monotonically along viridis
    for (int i = 0; i < 100; ++i) CHECK(viridis(i / 100.0).g <= viridis((i + 1) / 100.0).g);
}

TEST_CASE("scatter_plot: argument validation", "[io][plot]") {
    using twophase_sph::io::scatter_plot;
    using twophase_sph::io::scatter_plot_options;
    const std::vector<double> a = {0.0, 1.0, 2.0};
    const std::vector<double> b = {0.0, 1.0};
    const std::vector<double> empty;
    REQUIRE_THROWS_AS(scatter_plot(a, b, a, {}), std::invalid_argument);
    REQUIRE_THROWS_AS(scatter_plot(a, a, b, {}), std::invalid_argument);
    REQUIRE_THROWS_AS(scatter_plot(empty, empty, empty, {}), std::invalid_argument);
    scatter_plot_options o;
    o.width = 0;
    REQUIRE_THROWS_AS(scatter_plot(a, a, a, o), std::invalid_argument);
    o.width = 900;
    o.height = -5;
    REQUIRE_THROWS_AS(scatter_plot(a, a, a, o), std::invalid_argument);
    std::string msg;
    try {
        (void)scatter_plot(a, b, a, {});
    } catch (const std::invalid_argument& e) {
        msg = e.what();
    }
    CHECK(msg.find("differ") != std::string::npos);
}

TEST_CASE("scatter_plot: renders markers, frame and colour bar", "[io][plot]") {
    using twophase_sph::io::viridis;
    std::vector<double> x, y, v;
    for (int j = 0; j < 20; ++j)
        for (int i = 0; i < 40; ++i) {
            x.push_back(0.025 * i + 0.0125);
            y.push_back(0.025 * j + 0.0125);
            v.push_back(std::sin(6.0 * x.back()) * y.back());
        }
    twophase_sph::io::scatter_plot_options o;
    o.width = 600;
    o.height = 400;
    o.marker_radius = 2;
    o.title = "Test plot t=0.5";
    const image img = twophase_sph::io::scatter_plot(x, y, v, o);
    CHECK(img.width() == 600);
    CHECK(img.height() == 400);
    bool has_low = false, has_high = false, has_black = false;
    for (const rgb8& c : img.pixels()) {
        has_low = has_low || c == viridis(0.0);
        has_high = has_high || c == viridis(1.0);
        has_black = has_black || c == rgb8{0, 0, 0};
    }
    CHECK(has_low);
    CHECK(has_high);
    CHECK(has_black);
    temp_dir dir;
    twophase_sph::io::write_png(dir.path / "scatter.png", img);
    const decoded_png d = decode_png(dir.path / "scatter.png");
    CHECK(d.width == 600);
    CHECK(d.height == 400);
    // Without the colour bar, a plot of one value draws only the background, the frame and text,
    // and the markers' one colour: the bar's gradient is gone.
    o.colour_bar = false;
    const std::vector<double> one(x.size(), 0.0);
    o.value_min = 0, o.value_max = 1;
    const image no_bar = twophase_sph::io::scatter_plot(x, y, one, o);
    o.colour_bar = true;
    const image with_bar = twophase_sph::io::scatter_plot(x, y, one, o);
    auto other_colours = [](const image& im) {
        int n = 0;
        for (const rgb8& p : im.pixels())
            n += !(p == rgb8{255, 255, 255} || p == rgb8{0, 0, 0} || p == viridis(0.0));
        return n;
    };
    CHECK(other_colours(no_bar) == 0);
    CHECK(other_colours(with_bar) > 100);  // the gradient: 16 px wide, at least 100 px tall
    // Data range [0.0125, 0.9875] x [0.0125, 0.4875] has aspect ~2:1; constant data works too.
    const std::vector<double> c1 = {3.0, 3.0};
    const image flat = twophase_sph::io::scatter_plot(c1, c1, c1, {});
    CHECK(flat.width() == 900);
}

}  // namespace test_png_writer
