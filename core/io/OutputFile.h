#pragma once

// The one writer of every file the program makes (scenes, exports, step sheets, images, the autosave, the
// census cache). Its rules:
// - the target is a regular file or a new name; anything else (a folder, a device such as /dev/null, a FIFO,
//   a socket) is refused before a byte is written, and stays what it is;
// - the bytes go to a temporary file in the target's folder, every write is checked, then fsync and close
//   are checked, and only then is the temporary renamed over the target: the old file stays whole until the
//   new one is, and on any failure the temporary is removed and the old file is untouched;
// - a replaced file keeps its permission bits;
// - a message names the file and the system's reason ("No space left on device").
// OutputFiles writes several files all or nothing (the numbered pictures of a step sheet).

#include <QtCore/QByteArray>
#include <QtCore/QIODevice>
#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace ou::io {

/// Why `file` may not be written ("FILE: cannot write: it is not a regular file (a FIFO)"), or "" when it is
/// a regular file or does not exist yet.
std::string targetProblem(const std::filesystem::path& file);

/// One file written through a temporary beside it. Not copyable; a file not committed leaves nothing behind.
class OutputFile {
public:
    explicit OutputFile(std::filesystem::path file);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    /// Check the target and create the temporary. False, with the reason in errorString(), when it cannot.
    bool open();
    /// Append `bytes` to the temporary (all of them, or false with the reason).
    bool write(std::string_view bytes);
    /// Everything written is on the disk (fsync) and the temporary closed; the target is not replaced yet.
    bool finish();
    /// finish(), then the temporary replaces the target (the target checked once more first).
    bool commit();
    /// Remove the temporary; the target stays as it was.
    void discard();

    const std::filesystem::path& file() const { return file_; }
    /// "FILE: cannot write: REASON", empty while nothing failed.
    const std::string& errorString() const { return error_; }

private:
    bool fail(const std::string& what, int error);

    std::filesystem::path file_;      ///< the target as named
    std::filesystem::path resolved_;  ///< the target with a symbolic link followed (the link stays a link)
    std::filesystem::path temporary_; ///< empty while there is none
    int fd_ = -1;
    bool finished_ = false;
    std::string error_;
};

/// A QIODevice over an OutputFile, for Qt's writers (QPdfWriter, QSvgGenerator, QImage::save, GifWriter):
/// every write goes straight to the file and is checked; a failed one returns -1 and errorString() has the
/// file's reason. The device does not own the file; commit the file after the writer is done.
class OutputDevice : public QIODevice {
public:
    explicit OutputDevice(OutputFile& file);
    bool isSequential() const override { return true; }

protected:
    qint64 readData(char*, qint64) override { return -1; }
    qint64 writeData(const char* data, qint64 size) override;

private:
    OutputFile& file_;
};

/// Several files all or nothing: each is written whole to its temporary, and only when every one is are
/// they renamed over their targets. On failure no target has changed and no temporary is left.
class OutputFiles {
public:
    /// Open another file of the set; nullptr (with the reason in errorString()) when it cannot be.
    OutputFile* add(const std::filesystem::path& file);
    /// Finish every file, check every target again, then rename them all. False when any of that fails, or
    /// an add() failed before.
    bool commit();
    const std::string& errorString() const { return error_; }

private:
    std::vector<std::unique_ptr<OutputFile>> files_;
    std::string error_;
    bool failed_ = false; ///< a file could not be opened or written: nothing will be committed
};

/// Write `bytes` as `file` through an OutputFile: "" when done, else the message.
std::string writeFile(const std::filesystem::path& file, std::string_view bytes);
/// The same for what a Qt writer left in a QBuffer.
std::string writeFile(const std::filesystem::path& file, const QByteArray& bytes);

} // namespace ou::io
