#include <algorithm>
#include <cctype>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <thirdeye/core/Error.hpp>
#include <thirdeye/core/ImageFile.hpp>
#include <thirdeye/core/InputFile.hpp>

namespace te {

namespace {

using Bytes = std::span<const unsigned char>;

std::uint32_t be16(Bytes b, std::size_t i) {
    return (std::uint32_t(b[i]) << 8) | b[i + 1];
}
std::uint32_t be32(Bytes b, std::size_t i) {
    return (be16(b, i) << 16) | be16(b, i + 2);
}
std::uint32_t le16(Bytes b, std::size_t i) {
    return (std::uint32_t(b[i + 1]) << 8) | b[i];
}
std::uint32_t le32(Bytes b, std::size_t i) {
    return (le16(b, i + 2) << 16) | le16(b, i);
}

std::optional<ImageHeader> jpeg(Bytes b) {
    ImageHeader h{"JPEG", 0, 0, false};
    std::size_t i = 2;
    while (i + 1 < b.size()) {
        if (b[i] != 0xFF)
            return h; // not a marker where one must be: let the decoder judge
        while (i < b.size() && b[i] == 0xFF)
            ++i;
        if (i >= b.size())
            break;
        const unsigned m = b[i++];
        if (m == 0xD8 || m == 0x01 || (m >= 0xD0 && m <= 0xD7))
            continue;
        if (i + 2 > b.size())
            break;
        const std::size_t len = be16(b, i);
        if (len < 2)
            return h;
        const bool sof = m >= 0xC0 && m <= 0xCF && m != 0xC4 && m != 0xC8 && m != 0xCC;
        if (sof && i + 7 <= b.size()) {
            h.height = be16(b, i + 3);
            h.width = be16(b, i + 5);
        }
        if (m == 0xDA) { // start of scan: the entropy-coded data follows
            // 0xFF 0xD9 cannot occur inside it (0xFF is stuffed as 0xFF 0x00),
            // so its absence means the file stops early.
            bool end = false;
            for (std::size_t k = i + len; k + 1 < b.size() && !end; ++k)
                end = b[k] == 0xFF && b[k + 1] == 0xD9;
            h.truncated = !end;
            return h;
        }
        i += len;
    }
    h.truncated = true; // no scan at all
    return h;
}

std::optional<ImageHeader> pnm(Bytes b) {
    std::size_t i = 2;
    std::uint64_t v[2] = {0, 0};
    for (auto& out : v) {
        for (;;) { // whitespace and comments
            while (i < b.size() && std::isspace(static_cast<int>(b[i])))
                ++i;
            if (i < b.size() && b[i] == '#') {
                while (i < b.size() && b[i] != '\n')
                    ++i;
                continue;
            }
            break;
        }
        // Every digit is read (OpenCV reads them all too); the value
        // saturates far above any cap instead of wrapping or stopping short.
        std::size_t digits = 0;
        while (i < b.size() && b[i] >= '0' && b[i] <= '9') {
            out = std::min<std::uint64_t>(out * 10 + (b[i++] - '0'), 1ull << 40);
            ++digits;
        }
        if (digits == 0)
            return std::nullopt;
    }
    return ImageHeader{"PNM", v[0], v[1], false};
}

std::optional<ImageHeader> tiff(Bytes b) {
    const bool little = b[0] == 'I';
    const auto u16 = [&](std::size_t i) { return little ? le16(b, i) : be16(b, i); };
    const auto u32 = [&](std::size_t i) { return little ? le32(b, i) : be32(b, i); };
    const std::size_t ifd = u32(4);
    if (ifd + 2 > b.size())
        return std::nullopt;
    const std::size_t n = u16(ifd);
    ImageHeader h{"TIFF", 0, 0, false};
    for (std::size_t e = 0; e < n && ifd + 2 + 12 * (e + 1) <= b.size(); ++e) {
        const std::size_t at = ifd + 2 + 12 * e;
        const unsigned tag = u16(at), type = u16(at + 2);
        if (tag != 256 && tag != 257)
            continue;
        // libtiff takes a width or height of one (S)BYTE, (S)SHORT or (S)LONG,
        // stored in the entry; anything else (a LONG8 at an offset) is not
        // read here, so the file is not decoded.
        if (u32(at + 4) != 1 ||
            (type != 1 && type != 3 && type != 4 && type != 6 && type != 8 && type != 9))
            return std::nullopt;
        const std::uint64_t value = type == 3 || type == 8 ? u16(at + 8) : u32(at + 8);
        // A repeated tag: the larger value (whichever libtiff keeps stays in the cap).
        auto& dim = tag == 256 ? h.width : h.height;
        dim = std::max(dim, value);
    }
    if (h.width == 0 && h.height == 0)
        return std::nullopt;
    return h;
}

std::optional<ImageHeader> webp(Bytes b) {
    if (b.size() < 30)
        return std::nullopt;
    const std::string chunk(reinterpret_cast<const char*>(b.data() + 12), 4);
    if (chunk == "VP8 " && b[23] == 0x9D && b[24] == 0x01 && b[25] == 0x2A)
        return ImageHeader{"WebP", le16(b, 26) & 0x3FFF, le16(b, 28) & 0x3FFF, false};
    if (chunk == "VP8L" && b[20] == 0x2F) {
        const std::uint32_t bits = le32(b, 21);
        return ImageHeader{"WebP", (bits & 0x3FFF) + 1u, ((bits >> 14) & 0x3FFF) + 1u, false};
    }
    if (chunk == "VP8X") {
        const std::uint64_t w = (b[24] | (b[25] << 8) | (b[26] << 16)) + 1u;
        const std::uint64_t h = (b[27] | (b[28] << 8) | (b[29] << 16)) + 1u;
        return ImageHeader{"WebP", w, h, false};
    }
    return std::nullopt;
}

} // namespace

std::optional<ImageHeader> readImageHeader(Bytes b) {
    // OpenCV picks a decoder by its own signature checks, in its own order;
    // all look at the first bytes but DICOM's, which claims any file with
    // "DICM" at byte 128 that an earlier decoder declined (a PNM or WebP
    // whose decoder rejects it): found by fuzz_image, a WebP/DICOM polyglot
    // made GDCM allocate 4 GB. So such a file is not an image read here.
    if (b.size() >= 132 && std::equal(b.begin() + 128, b.begin() + 132, "DICM"))
        return std::nullopt;
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
    if (b.size() >= 24 && std::equal(png, png + 8, b.begin()))
        return ImageHeader{"PNG", be32(b, 16), be32(b, 20), false};
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF)
        return jpeg(b);
    if (b.size() >= 26 && b[0] == 'B' && b[1] == 'M') {
        if (le32(b, 14) == 12) // BITMAPCOREHEADER (OS/2): 16-bit width and height
            return ImageHeader{"BMP", le16(b, 18), le16(b, 20), false};
        const auto w = static_cast<std::int32_t>(le32(b, 18));
        const auto h = static_cast<std::int32_t>(le32(b, 22));
        const auto mag = [](std::int32_t v) {
            return v < 0 ? std::uint64_t(-static_cast<std::int64_t>(v)) : std::uint64_t(v);
        };
        return ImageHeader{"BMP", mag(w), mag(h), false};
    }
    if (b.size() >= 3 && b[0] == 'P' && b[1] >= '1' && b[1] <= '6')
        return pnm(b);
    if (b.size() >= 8 && ((b[0] == 'I' && b[1] == 'I' && b[2] == 42 && b[3] == 0) ||
                          (b[0] == 'M' && b[1] == 'M' && b[2] == 0 && b[3] == 42)))
        return tiff(b);
    if (b.size() >= 16 && std::equal(b.begin(), b.begin() + 4, "RIFF") &&
        std::equal(b.begin() + 8, b.begin() + 12, "WEBP"))
        return webp(b);
    return std::nullopt;
}

std::string decodeImage(Bytes bytes, int flags, cv::Mat& out) {
    out.release();
    if (bytes.empty())
        return "the file is empty (0 bytes)";
    const std::uint64_t cap = limits().imagePixels;
    const auto tooMany = [&](std::uint64_t w, std::uint64_t h) {
        return "declares " + std::to_string(w) + "x" + std::to_string(h) +
               " pixels; the limit is " + std::to_string(cap) + " pixels (raise it with " +
               limitKeys::imagePixels + ")";
    };
    const auto header = readImageHeader(bytes);
    // Only formats whose declared size is read here are decoded: OpenCV's
    // other decoders (PAM, PFM, Radiance HDR, Sun raster, JPEG 2000, OpenEXR,
    // DICOM) allocate whatever their header declares, up to 2^30 pixels,
    // before reading any data: a 100-byte Radiance, PAM, PFM or Sun raster
    // file declaring 30000x30000 pixels made OpenCV allocate 2.7 GB.
    if (!header)
        return "it is not an image OpenCV can decode (corrupt, truncated or an unsupported format)";
    if (header->width == 0 || header->height == 0)
        return "its " + header->format + " header declares an empty image (" +
               std::to_string(header->width) + "x" + std::to_string(header->height) + ")";
    std::uint64_t pixels = 0;
    if (header->width > cap || header->height > cap ||
        __builtin_mul_overflow(header->width, header->height, &pixels) || pixels > cap)
        return tooMany(header->width, header->height);
    if (header->truncated)
        return "the JPEG data is truncated (no end-of-image marker)";
    if (bytes.size() > static_cast<std::size_t>(INT32_MAX))
        return "it is larger than 2 GiB";
    try {
        const cv::Mat raw(1, static_cast<int>(bytes.size()), CV_8U,
                          const_cast<unsigned char*>(bytes.data()));
        out = cv::imdecode(raw, flags);
    } catch (const cv::Exception&) {
        out.release();
        return "OpenCV cannot decode it (corrupt, or too large for OpenCV's own limits)";
    }
    if (out.empty())
        return "it is not an image OpenCV can decode (corrupt, truncated or an unsupported format)";
    if (static_cast<std::uint64_t>(out.total()) > cap) {
        const auto w = static_cast<std::uint64_t>(out.cols),
                   h = static_cast<std::uint64_t>(out.rows);
        out.release();
        return tooMany(w, h);
    }
    return {};
}

std::string readImageFile(const std::filesystem::path& file, int flags, cv::Mat& out) {
    std::string bytes;
    try {
        bytes = readInputFile(file, limits().imageBytes, limitKeys::imageBytes);
    } catch (const Error& e) {
        out.release();
        return e.what();
    }
    return decodeImage({reinterpret_cast<const unsigned char*>(bytes.data()), bytes.size()}, flags,
                       out);
}

} // namespace te
