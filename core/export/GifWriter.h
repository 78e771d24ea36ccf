#pragma once

// An animated GIF (GIF89a) written frame by frame: Qt reads GIF but cannot write it. Written from the GIF89a
// specification (W3C/CompuServe, 1990): a logical screen with one global colour table, the NETSCAPE2.0
// application extension for looping, and per frame a graphic control extension (its delay) and an image
// whose pixels are compressed with variable-code-size LZW.

#include <QtCore/QByteArray>
#include <QtGui/QImage>
#include <cstdint>
#include <string>
#include <vector>

class QIODevice;

namespace ou::exporters {

/// A global colour table for frames like `samples` (at most 256 colours): every colour they use when they use
/// at most 256; otherwise `keyColors` (white, the outline, the ropes' colours and their shades: what must
/// come out exact), then the colours used most, each at least a small distance from those already taken
/// (the blends of antialiased edges fill the rest; the encoder maps every pixel to its nearest entry).
std::vector<QRgb> gifPalette(const std::vector<QImage>& samples, const std::vector<QRgb>& keyColors);

/// Writes an animated GIF to a device, a frame at a time (only the previous frame's pixels are kept).
/// Frames after the first are stored as the rectangle that changed, drawn over the frame before (disposal
/// "do not dispose").
class GifWriter {
public:
    /// The screen is `width` × `height` (1 to 65535 each); `palette`: 1 to 256 colours; `loops`: how many
    /// times the animation plays, 0 forever.
    GifWriter(QIODevice& out, int width, int height, std::vector<QRgb> palette, int loops = 0);

    /// Append a frame of the screen's size, shown `delay` hundredths of a second (0 to 65535). False, with
    /// the reason in errorString(), when the frame is the wrong size or the device refuses the bytes.
    bool addFrame(const QImage& image, int delay);
    /// Write the trailer. False when nothing was written or the device refused.
    bool finish();

    int frameCount() const { return frames_; }
    std::string errorString() const { return error_; }

private:
    bool put(const QByteArray& bytes);
    bool writeHeader();
    /// The palette index of each pixel (its nearest colour).
    std::vector<std::uint8_t> indicesOf(const QImage& image);

    QIODevice& out_;
    int width_, height_;
    std::vector<QRgb> palette_;
    int loops_;
    int tableBits_ = 1; ///< the global table holds 2^tableBits_ entries
    std::vector<std::uint8_t> previous_;
    int frames_ = 0;
    bool headerWritten_ = false;
    std::string error_;
};

/// The pixels `indices` (each below 2^minCodeSize) compressed as a GIF image's data: the LZW code size byte,
/// the codes in sub-blocks of at most 255 bytes, and the empty block that ends them. `minCodeSize` is 2 to 8.
QByteArray gifImageData(const std::vector<std::uint8_t>& indices, int minCodeSize);

} // namespace ou::exporters
