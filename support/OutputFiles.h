//===- OutputFiles.h - every file a run writes, all or none ---------------===//
//
// rigc never writes a file it has not finished computing, never leaves half a
// file, and never destroys what `-o` names. Every command stages each file it
// writes (`-o`, `--depfile`, `--dump-dir`, `--write-character`) in one
// OutputSet and commits it when every step succeeded; commit() writes all of
// them or none. How each path is written:
//
//   "" "-" /dev/stdout /dev/stderr /dev/fd/N /proc/self/fd/N
//            written to that descriptor (no file is opened or replaced)
//   a device, a FIFO, a socket (anything not a regular file or directory)
//            opened and written straight through, never replaced
//   a symlink
//            followed to the file it names (the link stays a link)
//   a regular file, or nothing yet
//            written to a new, uniquely named temporary file beside it
//            (created with O_EXCL: a planted name or link cannot be
//            followed), given the existing file's mode, and owner and group
//            where allowed, then renamed over it. Concurrent writers each
//            rename a whole file, so the last rename wins and no reader sees
//            a partial one. A hard link to the old file keeps the old
//            contents. A file without write permission is refused, not
//            replaced (a Perforce workspace marks files read-only until they
//            are opened for edit).
//
// Refused before anything is written: an output that is a file the run read
// (compared by device and inode, so `./a.xml`, `a.xml`, a symlink or a hard
// link to it are all caught), and two outputs naming the same file. Every
// refusal and every write error is an `error:` on the DiagnosticEngine
// naming the path and the flag that gave it.
//
//===----------------------------------------------------------------------===//
#pragma once

#include "support/Diagnostics.h"

#include <string>
#include <vector>

namespace rigc {

class OutputSet {
public:
  /// Stages `data` for `path` ("" or "-": standard output). `flag` names the
  /// option that gave the path in messages: "-o", "--depfile", ...
  void add(std::string path, std::string data, std::string flag = "-o");
  /// A directory commit() creates (with its parents) before writing; it is
  /// removed again when the commit fails and it was created by it.
  void addDirectory(std::string path, std::string flag);
  /// A file the run read, besides the files of the engine's SourceManager
  /// (which are always protected): no output may replace it.
  void addInput(std::string path);

  /// Writes every staged file, or none. Writes nothing and returns false when
  /// `diag` has counted an error (a step failed, or -Werror); otherwise
  /// returns false after diagnosing a refusal or a write error.
  bool commit(DiagnosticEngine &diag);

  bool empty() const { return files_.empty(); }

private:
  struct File {
    std::string path;
    std::string data;
    std::string flag;
  };
  struct Directory {
    std::string path;
    std::string flag;
  };
  std::vector<File> files_;
  std::vector<Directory> directories_;
  std::vector<std::string> inputs_;
};

/// One file as commit() writes it: OutputSet{path, data}.commit(diag).
bool writeOutputFile(const std::string &path, const std::string &data, DiagnosticEngine &diag,
                     const std::string &flag = "-o");

} // namespace rigc
