#include "export/GifWriter.h"

#include <QtCore/QIODevice>
#include <algorithm>
#include <array>
#include <unordered_map>

namespace ou::exporters {

namespace {

/// The GIF's LZW codes are at most 12 bits: a code table holds 4096 entries.
constexpr int maxCodeBits = 12;
constexpr int maxCodes = 1 << maxCodeBits;

void putShort(QByteArray& bytes, int value) {
    bytes.append(char(value & 0xff));
    bytes.append(char((value >> 8) & 0xff));
}

/// Codes packed least significant bit first into bytes, the bytes cut into data sub-blocks (a count byte,
/// then up to 255 bytes), as the specification's appendix F packs them.
class CodeStream {
public:
    explicit CodeStream(QByteArray& out) : out_(out) {}

    void put(int code, int bits) {
        buffer_ |= std::uint32_t(code) << filled_;
        filled_ += bits;
        while (filled_ >= 8) {
            byte(std::uint8_t(buffer_ & 0xff));
            buffer_ >>= 8;
            filled_ -= 8;
        }
    }

    /// The last partial byte and block, and the block terminator.
    void finish() {
        if (filled_ > 0) {
            byte(std::uint8_t(buffer_ & 0xff));
            buffer_ = 0;
            filled_ = 0;
        }
        flushBlock();
        out_.append(char(0));
    }

private:
    void byte(std::uint8_t b) {
        block_[std::size_t(blockSize_++)] = b;
        if (blockSize_ == 255) {
            flushBlock();
        }
    }
    void flushBlock() {
        if (blockSize_ > 0) {
            out_.append(char(blockSize_));
            out_.append(reinterpret_cast<const char*>(block_.data()), blockSize_);
            blockSize_ = 0;
        }
    }

    QByteArray& out_;
    std::uint32_t buffer_ = 0;
    int filled_ = 0;
    std::array<std::uint8_t, 255> block_{};
    int blockSize_ = 0;
};

/// The LZW string table: each entry a known string (a prefix code and one more pixel) and its code, in an
/// open-addressing hash table that a clear code empties at once.
class StringTable {
public:
    StringTable() { clear(); }
    void clear() { keys_.fill(-1); }
    /// The code of the string `prefix` + `pixel`, or -1.
    int find(int prefix, int pixel) const {
        const int key = (prefix << 8) | pixel;
        for (std::size_t h = slot(key);; h = (h + 1) % size) {
            if (keys_[h] == key) {
                return codes_[h];
            }
            if (keys_[h] < 0) {
                return -1;
            }
        }
    }
    void add(int prefix, int pixel, int code) {
        const int key = (prefix << 8) | pixel;
        std::size_t h = slot(key);
        while (keys_[h] >= 0) {
            h = (h + 1) % size;
        }
        keys_[h] = key;
        codes_[h] = code;
    }

private:
    static constexpr std::size_t size = 9973; // a prime over twice the 4096 entries
    static std::size_t slot(int key) { return std::size_t(std::uint32_t(key) * 2654435761u) % size; }
    std::array<int, size> keys_{};
    std::array<int, size> codes_{};
};

int distance(QRgb a, QRgb b) {
    return std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
}

} // namespace

QByteArray gifImageData(const std::vector<std::uint8_t>& indices, int minCodeSize) {
    QByteArray out;
    out.append(char(minCodeSize));
    CodeStream codes(out);
    const int clearCode = 1 << minCodeSize, endCode = clearCode + 1;
    StringTable table;
    int next = endCode + 1;
    int bits = minCodeSize + 1;
    codes.put(clearCode, bits);
    if (indices.empty()) {
        codes.put(endCode, bits);
        codes.finish();
        return out;
    }
    int prefix = indices[0];
    for (std::size_t i = 1; i < indices.size(); ++i) {
        const int pixel = indices[i];
        if (const int known = table.find(prefix, pixel); known >= 0) {
            prefix = known;
            continue;
        }
        codes.put(prefix, bits);
        if (next < maxCodes) {
            table.add(prefix, pixel, next++);
            // The decoder adds each entry one code later than the encoder, so it widens its codes when the
            // entry after the widest code of the current size is made: the next code written is read wider
            // once `next` passes 2^bits.
            if (next > (1 << bits) && bits < maxCodeBits) {
                ++bits;
            }
        } else {
            // The table is full: start again (the clear code at the full width).
            codes.put(clearCode, bits);
            table.clear();
            next = endCode + 1;
            bits = minCodeSize + 1;
        }
        prefix = pixel;
    }
    codes.put(prefix, bits);
    // The end code may take one more bit: the decoder has added the entry of the last code by now.
    if (next < maxCodes && next + 1 > (1 << bits) && bits < maxCodeBits) {
        ++bits;
    }
    codes.put(endCode, bits);
    codes.finish();
    return out;
}

std::vector<QRgb> gifPalette(const std::vector<QImage>& samples, const std::vector<QRgb>& keyColors) {
    std::unordered_map<QRgb, std::size_t> used;
    for (const QImage& sample : samples) {
        const QImage image = sample.convertToFormat(QImage::Format_RGB32);
        for (int y = 0; y < image.height(); ++y) {
            const QRgb* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
            for (int x = 0; x < image.width(); ++x) {
                ++used[line[x] | 0xff000000u];
            }
        }
    }
    std::vector<QRgb> palette;
    const auto add = [&](QRgb c) {
        c |= 0xff000000u;
        if (palette.size() < 256 && std::find(palette.begin(), palette.end(), c) == palette.end()) {
            palette.push_back(c);
        }
    };
    std::vector<std::pair<std::size_t, QRgb>> byUse;
    for (const auto& [colour, count] : used) {
        byUse.emplace_back(count, colour);
    }
    // Most used first; ties by colour, so that the palette does not depend on the hash table's order.
    std::sort(byUse.begin(), byUse.end(), [](const auto& a, const auto& b) {
        return a.first != b.first ? a.first > b.first : a.second < b.second;
    });
    if (used.size() + keyColors.size() <= 256) {
        for (const QRgb c : keyColors) {
            add(c);
        }
        for (const auto& entry : byUse) {
            add(entry.second);
        }
    } else {
        for (const QRgb c : keyColors) {
            add(c);
        }
        // Colours closer than this to one taken would spend an entry on a shade the eye does not tell apart.
        for (const int apart : {12, 6, 0}) {
            for (const auto& entry : byUse) {
                if (palette.size() >= 256) {
                    break;
                }
                const bool far = std::all_of(palette.begin(), palette.end(),
                                             [&](QRgb p) { return distance(p, entry.second) > apart; });
                if (far) {
                    add(entry.second);
                }
            }
        }
    }
    if (palette.empty()) {
        palette.push_back(0xffffffffu);
    }
    return palette;
}

GifWriter::GifWriter(QIODevice& out, int width, int height, std::vector<QRgb> palette, int loops)
    : out_(out), width_(width), height_(height), palette_(std::move(palette)), loops_(loops) {
    if (palette_.empty()) {
        palette_.push_back(0xffffffffu);
    }
    palette_.resize(std::min<std::size_t>(palette_.size(), 256));
    while ((1 << tableBits_) < int(palette_.size())) {
        ++tableBits_;
    }
}

bool GifWriter::put(const QByteArray& bytes) {
    if (out_.write(bytes) != bytes.size()) {
        error_ = "cannot write the GIF: " + out_.errorString().toStdString();
        return false;
    }
    return true;
}

bool GifWriter::writeHeader() {
    if (width_ < 1 || height_ < 1 || width_ > 65535 || height_ > 65535) {
        error_ = "a GIF is 1 to 65535 pixels each way, not " + std::to_string(width_) + " × " +
                 std::to_string(height_);
        return false;
    }
    QByteArray h("GIF89a");
    // Logical screen descriptor: the size, then a global colour table of 2^tableBits_ entries (8 bits of
    // colour resolution), background colour 0, square pixels.
    putShort(h, width_);
    putShort(h, height_);
    h.append(char(0x80 | (7 << 4) | (tableBits_ - 1)));
    h.append(char(0));
    h.append(char(0));
    for (int i = 0; i < (1 << tableBits_); ++i) {
        const QRgb c = i < int(palette_.size()) ? palette_[std::size_t(i)] : 0u;
        h.append(char(qRed(c)));
        h.append(char(qGreen(c)));
        h.append(char(qBlue(c)));
    }
    // The NETSCAPE2.0 application extension: sub-block 1 holds the loop count.
    h.append("\x21\xff\x0b", 3);
    h.append("NETSCAPE2.0");
    h.append("\x03\x01", 2);
    putShort(h, std::clamp(loops_, 0, 65535));
    h.append(char(0));
    headerWritten_ = true;
    return put(h);
}

std::vector<std::uint8_t> GifWriter::indicesOf(const QImage& frame) {
    const QImage image = frame.convertToFormat(QImage::Format_RGB32);
    std::vector<std::uint8_t> indices(std::size_t(width_) * std::size_t(height_));
    std::unordered_map<QRgb, std::uint8_t> nearest;
    QRgb last = 0;
    std::uint8_t lastIndex = 0;
    bool haveLast = false;
    for (int y = 0; y < height_; ++y) {
        const QRgb* line = reinterpret_cast<const QRgb*>(image.constScanLine(y));
        for (int x = 0; x < width_; ++x) {
            const QRgb c = line[x] | 0xff000000u;
            if (!haveLast || c != last) {
                auto it = nearest.find(c);
                if (it == nearest.end()) {
                    std::size_t best = 0;
                    int bestDistance = 1 << 30;
                    for (std::size_t k = 0; k < palette_.size(); ++k) {
                        const int dr = qRed(c) - qRed(palette_[k]), dg = qGreen(c) - qGreen(palette_[k]),
                                  db = qBlue(c) - qBlue(palette_[k]);
                        const int d = dr * dr + dg * dg + db * db;
                        if (d < bestDistance) {
                            bestDistance = d;
                            best = k;
                        }
                    }
                    it = nearest.emplace(c, std::uint8_t(best)).first;
                }
                last = c;
                lastIndex = it->second;
                haveLast = true;
            }
            indices[std::size_t(y) * std::size_t(width_) + std::size_t(x)] = lastIndex;
        }
    }
    return indices;
}

bool GifWriter::addFrame(const QImage& image, int delay) {
    if (!headerWritten_ && !writeHeader()) {
        return false;
    }
    if (image.width() != width_ || image.height() != height_) {
        error_ = "frame " + std::to_string(frames_ + 1) + " is " + std::to_string(image.width()) + " × " +
                 std::to_string(image.height()) + ", not the animation's " + std::to_string(width_) + " × " +
                 std::to_string(height_);
        return false;
    }
    std::vector<std::uint8_t> indices = indicesOf(image);
    // The rectangle that changed since the last frame (all of the first); a frame that changes nothing is
    // one pixel, so that its delay still counts.
    int left = 0, top = 0, right = width_ - 1, bottom = height_ - 1;
    if (!previous_.empty()) {
        left = width_;
        top = height_;
        right = -1;
        bottom = -1;
        for (int y = 0; y < height_; ++y) {
            const std::size_t row = std::size_t(y) * std::size_t(width_);
            for (int x = 0; x < width_; ++x) {
                if (indices[row + std::size_t(x)] != previous_[row + std::size_t(x)]) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
            }
        }
        if (right < 0) {
            left = right = top = bottom = 0;
        }
    }
    const int w = right - left + 1, h = bottom - top + 1;
    std::vector<std::uint8_t> rect;
    rect.reserve(std::size_t(w) * std::size_t(h));
    for (int y = top; y <= bottom; ++y) {
        const auto row = indices.begin() + std::ptrdiff_t(y) * width_;
        rect.insert(rect.end(), row + left, row + right + 1);
    }
    QByteArray bytes;
    // Graphic control extension: disposal 1 (leave the frame in place), no transparency, the delay.
    bytes.append("\x21\xf9\x04", 3);
    bytes.append(char(1 << 2));
    putShort(bytes, std::clamp(delay, 0, 65535));
    bytes.append(char(0));
    bytes.append(char(0));
    // Image descriptor: where the rectangle lies, no local colour table, not interlaced.
    bytes.append(char(0x2c));
    putShort(bytes, left);
    putShort(bytes, top);
    putShort(bytes, w);
    putShort(bytes, h);
    bytes.append(char(0));
    bytes.append(gifImageData(rect, std::max(2, tableBits_)));
    if (!put(bytes)) {
        return false;
    }
    previous_ = std::move(indices);
    ++frames_;
    return true;
}

bool GifWriter::finish() {
    if (frames_ == 0) {
        error_ = "a GIF needs at least one frame";
        return false;
    }
    return put(QByteArray(1, char(0x3b)));
}

} // namespace ou::exporters
