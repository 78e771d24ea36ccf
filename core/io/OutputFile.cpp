#include "io/OutputFile.h"

#include <atomic>
#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <system_error>
#include <unistd.h>

namespace ou::io {

namespace {

/// The system's reason for `error` ("No space left on device"); std::strerror is not guaranteed thread-safe.
std::string reason(int error) {
    return std::system_category().message(error);
}

std::string kindOf(mode_t mode) {
    if (S_ISDIR(mode)) {
        return "a folder";
    }
    if (S_ISCHR(mode) || S_ISBLK(mode)) {
        return "a device";
    }
    if (S_ISFIFO(mode)) {
        return "a FIFO";
    }
    if (S_ISSOCK(mode)) {
        return "a socket";
    }
    return "not a file";
}

/// The folder a file is in ("." for a bare name).
std::filesystem::path folderOf(const std::filesystem::path& file) {
    const std::filesystem::path folder = file.parent_path();
    return folder.empty() ? std::filesystem::path(".") : folder;
}

} // namespace

std::string targetProblem(const std::filesystem::path& file) {
    struct stat st {};
    if (::stat(file.c_str(), &st) != 0) {
        // A new name: whether its folder takes it is for the temporary's creation to say.
        return errno == ENOENT ? std::string() : file.string() + ": cannot write: " + reason(errno);
    }
    if (!S_ISREG(st.st_mode)) {
        return file.string() + ": cannot write: it is not a regular file (" + kindOf(st.st_mode) + ")";
    }
    return {};
}

OutputFile::OutputFile(std::filesystem::path file) : file_(std::move(file)), resolved_(file_) {}

OutputFile::~OutputFile() {
    discard();
}

bool OutputFile::fail(const std::string& what, int error) {
    error_ = file_.string() + ": " + what + ": " + reason(error);
    discard();
    return false;
}

bool OutputFile::open() {
    discard();
    error_.clear();
    finished_ = false;
    if (file_.empty()) {
        error_ = "no file name given";
        return false;
    }
    if (std::string problem = targetProblem(file_); !problem.empty()) {
        error_ = std::move(problem);
        return false;
    }
    // A symbolic link stays a link: the file it names is the one replaced.
    resolved_ = file_;
    std::error_code ec;
    if (std::filesystem::is_symlink(std::filesystem::symlink_status(file_, ec))) {
        if (const auto target = std::filesystem::canonical(file_, ec); !ec) {
            resolved_ = target;
        }
    }
    struct stat old {};
    const bool replacing = ::stat(resolved_.c_str(), &old) == 0;

    // A name of its own in the target's folder (the rename must not cross file systems); the mode of a new
    // file is what the umask leaves of 0666, as for any new file.
    static std::atomic<unsigned> counter{0};
    const std::filesystem::path folder = folderOf(resolved_);
    for (int attempt = 0; attempt < 100; ++attempt) {
        std::string name = ".";
        name += resolved_.filename().string();
        name += '.';
        name += std::to_string(::getpid());
        name += '-';
        name += std::to_string(counter++);
        name += ".part";
        const std::filesystem::path candidate = folder / name;
        fd_ = ::open(candidate.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
        if (fd_ >= 0) {
            temporary_ = candidate;
            break;
        }
        if (errno != EEXIST) {
            return fail("cannot write", errno);
        }
    }
    if (fd_ < 0) {
        return fail("cannot write", EEXIST);
    }
    if (replacing) {
        // The replaced file's permission bits (and, where allowed, its owner) carry over.
        if (::fchmod(fd_, old.st_mode & 07777) != 0) {
            return fail("cannot keep its permissions", errno);
        }
        if (old.st_uid != ::geteuid() || old.st_gid != ::getegid()) {
            [[maybe_unused]] const int ignored = ::fchown(fd_, old.st_uid, old.st_gid);
        }
    }
    return true;
}

bool OutputFile::write(std::string_view bytes) {
    if (fd_ < 0 || finished_) {
        if (error_.empty()) {
            error_ = file_.string() + ": cannot write: the file is not open";
        }
        return false;
    }
    while (!bytes.empty()) {
        const ssize_t n = ::write(fd_, bytes.data(), bytes.size());
        if (n < 0) {
            if (errno == EINTR) {
                continue;
            }
            return fail("cannot write", errno);
        }
        if (n == 0) {
            return fail("cannot write", EIO);
        }
        bytes.remove_prefix(std::size_t(n));
    }
    return true;
}

bool OutputFile::finish() {
    if (finished_) {
        return true;
    }
    if (fd_ < 0) {
        if (error_.empty()) {
            error_ = file_.string() + ": cannot write: the file is not open";
        }
        return false;
    }
    // A full disk can show only here (delayed allocation) or at close (a network file system).
    if (::fsync(fd_) != 0 && errno != EINVAL) {
        return fail("cannot write", errno);
    }
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0 && errno != EINTR) {
        return fail("cannot write", errno);
    }
    finished_ = true;
    return true;
}

bool OutputFile::commit() {
    if (!finish()) {
        return false;
    }
    // The target may have become something else while the file was written.
    if (std::string problem = targetProblem(resolved_); !problem.empty()) {
        error_ = std::move(problem);
        discard();
        return false;
    }
    if (::rename(temporary_.c_str(), resolved_.c_str()) != 0) {
        return fail("cannot replace it", errno);
    }
    temporary_.clear();
    // The rename itself on the disk (best effort: not every file system syncs a folder).
    if (const int dir = ::open(folderOf(resolved_).c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC); dir >= 0) {
        ::fsync(dir);
        ::close(dir);
    }
    return true;
}

void OutputFile::discard() {
    if (fd_ >= 0) {
        ::close(fd_);
        fd_ = -1;
    }
    if (!temporary_.empty()) {
        ::unlink(temporary_.c_str());
        temporary_.clear();
    }
    finished_ = false;
}

OutputDevice::OutputDevice(OutputFile& file) : file_(file) {
    QIODevice::open(QIODevice::WriteOnly | QIODevice::Unbuffered);
}

qint64 OutputDevice::writeData(const char* data, qint64 size) {
    if (!file_.write(std::string_view(data, std::size_t(size)))) {
        setErrorString(QString::fromStdString(file_.errorString()));
        return -1;
    }
    return size;
}

OutputFile* OutputFiles::add(const std::filesystem::path& file) {
    auto output = std::make_unique<OutputFile>(file);
    if (!output->open()) {
        error_ = output->errorString();
        files_.clear(); // the others' temporaries go too: the set can only fail now
        failed_ = true;
        return nullptr;
    }
    files_.push_back(std::move(output));
    return files_.back().get();
}

bool OutputFiles::commit() {
    if (failed_) {
        return false;
    }
    const auto failed = [this](const OutputFile& f) {
        error_ = f.errorString();
        files_.clear();
        failed_ = true;
        return false;
    };
    for (const auto& f : files_) {
        if (!f->finish()) {
            return failed(*f);
        }
    }
    for (const auto& f : files_) {
        if (std::string problem = targetProblem(f->file()); !problem.empty()) {
            error_ = std::move(problem);
            files_.clear();
            failed_ = true;
            return false;
        }
    }
    // Every file is whole on the disk: what remains are renames within their folders.
    for (const auto& f : files_) {
        if (!f->commit()) {
            return failed(*f);
        }
    }
    files_.clear();
    return true;
}

std::string writeFile(const std::filesystem::path& file, std::string_view bytes) {
    OutputFile out(file);
    if (!out.open() || !out.write(bytes) || !out.commit()) {
        return out.errorString();
    }
    return {};
}

std::string writeFile(const std::filesystem::path& file, const QByteArray& bytes) {
    return writeFile(file, std::string_view(bytes.constData(), std::size_t(bytes.size())));
}

} // namespace ou::io
