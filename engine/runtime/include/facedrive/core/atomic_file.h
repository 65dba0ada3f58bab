#pragma once
/// \file atomic_file.h
/// Output files that appear whole or not at all: write to a temporary beside the
/// target, rename over it on commit, delete the temporary otherwise.

#include <fstream>
#include <string>
#include <string_view>

#include <facedrive/core/result.h>

namespace fd {

/// Streams into `<path>.tmp-<pid>`; commit() renames it to `path`. Destroyed
/// without a successful commit, it removes the temporary, leaving no half file.
class AtomicFileWriter {
public:
    /// Opens the temporary; fails (naming the path) if it cannot be created.
    static Result<AtomicFileWriter> open(const std::string& path);

    std::ostream& stream() { return m_stream; }

    /// Flushes, closes and renames; fails if any write failed.
    Result<void> commit();

    AtomicFileWriter(AtomicFileWriter&& other) noexcept;
    AtomicFileWriter& operator=(AtomicFileWriter&&) = delete;
    ~AtomicFileWriter();

private:
    AtomicFileWriter(std::string path, std::string tempPath);
    std::string m_path;
    std::string m_tempPath;
    std::ofstream m_stream;
    bool m_committed = false;
};

/// Writes `bytes` to `path` atomically.
Result<void> writeFileAtomically(const std::string& path, std::string_view bytes);

/// A folder that appears whole or not at all: its files go into `<folder>.tmp-<pid>`
/// beside it, which commit() renames into place; destroyed without a commit, it removes
/// the temporary. `folder` must not exist or be an empty folder (which is replaced).
class AtomicFolderWriter {
public:
    /// Creates the temporary; `what` names the contents in the error for a folder in use.
    static Result<AtomicFolderWriter> open(const std::string& folder, const std::string& what);

    /// Writes `bytes` to `relativePath` inside the folder (its subfolders made as needed).
    Result<void> write(const std::string& relativePath, std::string_view bytes);

    /// Moves the finished folder into place.
    Result<void> commit();

    AtomicFolderWriter(AtomicFolderWriter&& other) noexcept;
    AtomicFolderWriter& operator=(AtomicFolderWriter&&) = delete;
    ~AtomicFolderWriter();

private:
    AtomicFolderWriter(std::string folder, std::string tempFolder);
    std::string m_folder;
    std::string m_tempFolder;
    bool m_committed = false;
};

}  // namespace fd
