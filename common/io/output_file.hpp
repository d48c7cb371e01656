#pragma once
/// @file output_file.hpp
/// Output files that are whole or absent (issue 12).
///
/// An OutputFile writes into a temporary file in the target's directory that
/// has no name while it is written (Linux O_TMPFILE; where the file system
/// lacks it, a uniquely named hidden file created with O_EXCL), checks every
/// write, and is committed only when asked: flushed, fsync'ed, given a unique
/// name, renamed over the target. Until then the target is untouched, and a
/// process killed while writing leaves nothing behind (with O_TMPFILE the
/// kernel frees the unnamed file). Of two runs writing one path at once, the
/// target ends as exactly one run's complete file, since rename(2) is atomic.
///
/// commit_together() commits several outputs as one: every file is staged
/// (flushed, synced, named) before the first is renamed, and if any step
/// fails, the targets already replaced are removed, so a failed run leaves
/// neither the mesh nor its summary.
///
/// Targets: a symlink is written through (the file it points to is replaced,
/// the link kept); an existing target that is not a regular file (a
/// directory, device, FIFO or socket) is refused.

#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace pillow::io {

class OutputFile {
 public:
  /// Unnamed (written through stream()) or named (for a library that opens
  /// files by name itself, Exodus II: it writes to temporary_path()).
  enum class Temporary { Unnamed, Named };

  /// Open a temporary for `path`.
  /// @throws std::runtime_error naming the path when the target is not a
  ///         regular file or its directory cannot hold a new file.
  explicit OutputFile(std::string path, Temporary kind = Temporary::Unnamed);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  /// Discards the temporary unless the file was committed.
  ~OutputFile();

  /// The stream to write the contents to (buffered; every write is checked at commit).
  std::ostream& stream();
  /// The path as the caller gave it.
  const std::string& path() const;
  /// Temporary::Named: where the contents are to be written, beside the target.
  std::string temporary_path() const;

  /// Flush and fsync the contents and give the temporary a unique name
  /// beside the target. @throws naming the path and the system's reason
  /// (e.g. "No space left on device").
  void stage();
  /// Rename the staged temporary over the target (and fsync the directory).
  void publish();
  /// Remove the published target again (a later file of the same set failed).
  void retract() noexcept;

  struct State;

 private:
  std::unique_ptr<State> state_;
};

/// Commit every file of `files` (each fully written) or none: stage all,
/// then publish all; on any failure, retract the published ones and rethrow.
void commit_together(const std::vector<OutputFile*>& files);

/// Write `text` to `path` as one OutputFile.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace pillow::io
