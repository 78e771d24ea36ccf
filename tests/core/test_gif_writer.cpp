// The GIF89a writer, read back by Qt's GIF reader (the qgif plugin) and by a small decoder written here from
// the specification, so that the test does not rest on one reader's leniency.

#include "export/GifWriter.h"

#include <QBuffer>
#include <QGuiApplication>
#include <QImageReader>
#include <QPainter>
#include <QTest>

using namespace ou;

namespace {

/// What the test's own decoder finds in a GIF.
struct Decoded {
    int width = 0, height = 0;
    int loops = -1; ///< from NETSCAPE2.0; -1 when absent
    std::vector<int> delays;
    std::vector<QImage> frames; ///< each the whole screen, the frames composited in order
    std::string error;
};

int shortAt(const QByteArray& b, qsizetype at) {
    return quint8(b[at]) | (quint8(b[at + 1]) << 8);
}

/// LZW decoding as the specification's appendix F describes it.
std::vector<int> lzwDecode(const QByteArray& data, int minCodeSize, std::string& error) {
    std::vector<int> out;
    const int clear = 1 << minCodeSize, end = clear + 1;
    std::vector<std::vector<int>> table;
    const auto reset = [&] {
        table.clear();
        for (int i = 0; i < clear + 2; ++i) {
            table.push_back({i});
        }
    };
    reset();
    int bits = minCodeSize + 1;
    qsizetype bit = 0;
    int previous = -1;
    while (bit + bits <= data.size() * 8) {
        int code = 0;
        for (int k = 0; k < bits; ++k, ++bit) {
            code |= ((quint8(data[bit / 8]) >> (bit % 8)) & 1) << k;
        }
        if (code == clear) {
            reset();
            bits = minCodeSize + 1;
            previous = -1;
            continue;
        }
        if (code == end) {
            return out;
        }
        std::vector<int> entry;
        if (code < int(table.size())) {
            entry = table[std::size_t(code)];
        } else if (code == int(table.size()) && previous >= 0) {
            entry = table[std::size_t(previous)];
            entry.push_back(entry[0]);
        } else {
            error = "code " + std::to_string(code) + " not in the table of " + std::to_string(table.size());
            return out;
        }
        out.insert(out.end(), entry.begin(), entry.end());
        if (previous >= 0 && table.size() < 4096) {
            std::vector<int> added = table[std::size_t(previous)];
            added.push_back(entry[0]);
            table.push_back(std::move(added));
            if (int(table.size()) == (1 << bits) && bits < 12) {
                ++bits;
            }
        }
        previous = code;
    }
    error = "no end code";
    return out;
}

Decoded decode(const QByteArray& gif) {
    Decoded d;
    if (!gif.startsWith("GIF89a")) {
        d.error = "no GIF89a header";
        return d;
    }
    d.width = shortAt(gif, 6);
    d.height = shortAt(gif, 8);
    const int packed = quint8(gif[10]);
    std::vector<QRgb> table;
    qsizetype at = 13;
    if (packed & 0x80) {
        const int entries = 1 << ((packed & 7) + 1);
        for (int i = 0; i < entries; ++i, at += 3) {
            table.push_back(qRgb(quint8(gif[at]), quint8(gif[at + 1]), quint8(gif[at + 2])));
        }
    }
    QImage screen(d.width, d.height, QImage::Format_RGB32);
    screen.fill(table.empty() ? 0u : table[0]);
    int delay = 0;
    while (at < gif.size()) {
        const int kind = quint8(gif[at++]);
        if (kind == 0x3b) {
            return d;
        }
        if (kind == 0x21) {
            const int label = quint8(gif[at++]);
            QByteArray blocks;
            while (int size = quint8(gif[at++])) {
                blocks += gif.mid(at, size);
                at += size;
            }
            if (label == 0xf9) {
                delay = shortAt(blocks, 1);
            } else if (label == 0xff && blocks.startsWith("NETSCAPE2.0")) {
                d.loops = shortAt(blocks, 12);
            }
        } else if (kind == 0x2c) {
            const int left = shortAt(gif, at), top = shortAt(gif, at + 2);
            const int w = shortAt(gif, at + 4), h = shortAt(gif, at + 6);
            at += 9;
            const int minCodeSize = quint8(gif[at++]);
            QByteArray data;
            while (int size = quint8(gif[at++])) {
                data += gif.mid(at, size);
                at += size;
            }
            const std::vector<int> pixels = lzwDecode(data, minCodeSize, d.error);
            if (!d.error.empty()) {
                return d;
            }
            if (pixels.size() != std::size_t(w) * std::size_t(h)) {
                d.error =
                    "frame of " + std::to_string(pixels.size()) + " pixels, not " + std::to_string(w * h);
                return d;
            }
            for (int y = 0; y < h; ++y) {
                for (int x = 0; x < w; ++x) {
                    screen.setPixel(left + x, top + y, table[std::size_t(pixels[std::size_t(y * w + x)])]);
                }
            }
            d.frames.push_back(screen.copy());
            d.delays.push_back(delay);
        } else {
            d.error = "unknown block " + std::to_string(kind);
            return d;
        }
    }
    d.error = "no trailer";
    return d;
}

/// A frame like the step pictures: white, a dark outlined band moving right by `shift`, and a grey noise
/// strip (many colours, so that the palette must choose) when `noisy`.
QImage frame(int shift, bool noisy) {
    QImage image(160, 90, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setPen(QPen(QColor(24, 24, 24), 14, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(QPointF(20 + shift, 30), QPointF(90 + shift, 60));
    painter.setPen(QPen(QColor(31, 119, 180), 10, Qt::SolidLine, Qt::RoundCap));
    painter.drawLine(QPointF(20 + shift, 30), QPointF(90 + shift, 60));
    painter.end();
    if (noisy) {
        for (int x = 0; x < 160; ++x) {
            for (int y = 80; y < 90; ++y) {
                image.setPixel(x, y, qRgb((x * 7 + y * 13) % 256, (x * 3) % 256, (y * 29 + x) % 256));
            }
        }
    }
    return image;
}

int worstDifference(const QImage& a, const QImage& b) {
    int worst = 0;
    for (int y = 0; y < a.height(); ++y) {
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            worst = std::max(worst, std::abs(qRed(p) - qRed(q)) + std::abs(qGreen(p) - qGreen(q)) +
                                        std::abs(qBlue(p) - qBlue(q)));
        }
    }
    return worst;
}

} // namespace

class TestGifWriter : public QObject {
    Q_OBJECT

private Q_SLOTS:
    void framesComeBackExactWhenTheyUseFewColours() {
        std::vector<QImage> frames;
        for (int k = 0; k < 6; ++k) {
            frames.push_back(frame(8 * k, false));
        }
        const std::vector<QRgb> palette = exporters::gifPalette(frames, {qRgb(255, 255, 255)});
        QVERIFY(palette.size() <= 256);
        QByteArray bytes;
        QBuffer buffer(&bytes);
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        exporters::GifWriter gif(buffer, 160, 90, palette);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            QVERIFY(gif.addFrame(frames[k], k == 0 ? 150 : 5));
        }
        // Unchanged frames still count, with their delays.
        QVERIFY(gif.addFrame(frames.back(), 300));
        QVERIFY(gif.finish());
        QCOMPARE(gif.frameCount(), 7);

        const Decoded d = decode(bytes);
        QVERIFY2(d.error.empty(), d.error.c_str());
        QCOMPARE(d.width, 160);
        QCOMPARE(d.height, 90);
        QCOMPARE(d.loops, 0);
        QCOMPARE(d.delays, (std::vector<int>{150, 5, 5, 5, 5, 5, 300}));
        QCOMPARE(int(d.frames.size()), 7);
        for (std::size_t k = 0; k < frames.size(); ++k) {
            QCOMPARE(worstDifference(d.frames[k], frames[k]), 0);
        }

        // Qt's reader agrees: the same frames, the delays in milliseconds, looping forever.
        QVERIFY2(QImageReader::supportedImageFormats().contains("gif"), "Qt's gif plugin is needed");
        buffer.close();
        QVERIFY(buffer.open(QIODevice::ReadOnly));
        QImageReader reader(&buffer, "gif");
        QCOMPARE(reader.imageCount(), 7);
        QCOMPARE(reader.loopCount(), -1); // Qt's word for forever
        for (int k = 0; k < 7; ++k) {
            QImage image;
            QVERIFY2(reader.read(&image), qPrintable(reader.errorString()));
            QCOMPARE(worstDifference(image.convertToFormat(QImage::Format_RGB32),
                                     frames[std::min<std::size_t>(std::size_t(k), frames.size() - 1)]),
                     0);
            QCOMPARE(reader.nextImageDelay(), k == 0 ? 1500 : (k == 6 ? 3000 : 50));
        }
    }

    void manyColoursKeepTheKeyColoursAndMapTheRestToTheNearest() {
        const std::vector<QImage> frames{frame(0, true), frame(20, true)};
        const QRgb blue = qRgb(31, 119, 180), outline = qRgb(24, 24, 24);
        const std::vector<QRgb> palette = exporters::gifPalette(frames, {qRgb(255, 255, 255), outline, blue});
        QCOMPARE(int(palette.size()), 256);
        QCOMPARE(palette[1] & 0xffffff, outline & 0xffffff);
        QCOMPARE(palette[2] & 0xffffff, blue & 0xffffff);
        QByteArray bytes;
        QBuffer buffer(&bytes);
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        exporters::GifWriter gif(buffer, 160, 90, palette, 3);
        for (const QImage& f : frames) {
            QVERIFY(gif.addFrame(f, 10));
        }
        QVERIFY(gif.finish());
        const Decoded d = decode(bytes);
        QVERIFY2(d.error.empty(), d.error.c_str());
        QCOMPARE(d.loops, 3);
        QCOMPARE(int(d.frames.size()), 2);
        // The key colours stay exact; each of the 1,600 colours of the noise comes back as its nearest
        // entry of the 256.
        for (int y = 80; y < 90; ++y) {
            for (int x = 0; x < 160; ++x) {
                const QRgb c = frames[1].pixel(x, y);
                QRgb nearest = palette[0];
                int best = 1 << 30;
                for (const QRgb p : palette) {
                    const int dr = qRed(c) - qRed(p), dg = qGreen(c) - qGreen(p), db = qBlue(c) - qBlue(p);
                    if (dr * dr + dg * dg + db * db < best) {
                        best = dr * dr + dg * dg + db * db;
                        nearest = p;
                    }
                }
                QCOMPARE(d.frames[1].pixel(x, y) & 0xffffff, nearest & 0xffffff);
            }
        }
        // The band's antialiased edges lost a few of their blends to the noise: each is within the distance
        // (12) under which the palette takes no second colour.
        const int edges = worstDifference(d.frames[1].copy(0, 0, 160, 75), frames[1].copy(0, 0, 160, 75));
        QVERIFY2(edges <= 12, qPrintable(QString::number(edges)));
    }

    void longImagesRestartTheCodeTable() {
        // 200 × 200 pixels of changing colours fill the 4096 codes more than once: the clear codes and the
        // 12-bit codes must read back.
        std::vector<std::uint8_t> pixels(200 * 200);
        for (std::size_t i = 0; i < pixels.size(); ++i) {
            pixels[i] = std::uint8_t((i * 2654435761u >> 13) & 0x3f);
        }
        const QByteArray data = exporters::gifImageData(pixels, 6);
        QCOMPARE(int(quint8(data[0])), 6);
        QByteArray codes;
        qsizetype at = 1;
        while (int size = quint8(data[at++])) {
            QVERIFY(size <= 255);
            codes += data.mid(at, size);
            at += size;
        }
        QCOMPARE(at, data.size());
        std::string error;
        const std::vector<int> back = lzwDecode(codes, 6, error);
        QVERIFY2(error.empty(), error.c_str());
        QCOMPARE(back.size(), pixels.size());
        QVERIFY(std::equal(back.begin(), back.end(), pixels.begin()));
    }

    void aFrameOfTheWrongSizeIsRefused() {
        QByteArray bytes;
        QBuffer buffer(&bytes);
        QVERIFY(buffer.open(QIODevice::WriteOnly));
        exporters::GifWriter gif(buffer, 160, 90, {qRgb(255, 255, 255)});
        QVERIFY(!gif.finish()); // no frame yet
        QVERIFY(!gif.addFrame(QImage(100, 90, QImage::Format_RGB32), 10));
        QVERIFY(QString::fromStdString(gif.errorString()).contains("not the animation's 160"));
    }
};

int main(int argc, char** argv) {
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM")) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
    }
    QGuiApplication app(argc, argv);
    TestGifWriter test;
    return QTest::qExec(&test, argc, argv);
}
#include "test_gif_writer.moc"
