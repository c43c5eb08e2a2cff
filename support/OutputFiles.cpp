#include "support/OutputFiles.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace rigc {

namespace fs = std::filesystem;

void OutputSet::add(std::string path, std::string data, std::string flag) {
  files_.push_back({std::move(path), std::move(data), std::move(flag)});
}

void OutputSet::addDirectory(std::string path, std::string flag) {
  directories_.push_back({std::move(path), std::move(flag)});
}

void OutputSet::addInput(std::string path) { inputs_.push_back(std::move(path)); }

namespace {

/// The descriptor a path stands for without naming a file: "" and "-" are
/// standard output, and so are the names the system gives its descriptors
/// (opening /dev/stdout would start at offset 0 of a redirected file and
/// truncate it). -1 for every other path.
int descriptorOf(const std::string &path) {
  if (path.empty() || path == "-" || path == "/dev/stdout")
    return STDOUT_FILENO;
  if (path == "/dev/stderr")
    return STDERR_FILENO;
  for (std::string_view prefix : {std::string_view("/dev/fd/"), std::string_view("/proc/self/fd/")}) {
    std::string_view rest = std::string_view(path).substr(std::min(path.size(), prefix.size()));
    if (path.compare(0, prefix.size(), prefix) != 0 || rest.empty() || rest.size() > 6 ||
        rest.find_first_not_of("0123456789") != std::string_view::npos)
      continue;
    return std::stoi(std::string(rest));
  }
  return -1;
}

/// How messages name a path: standard output has no file name.
std::string displayName(const std::string &path) {
  return path.empty() || path == "-" ? std::string("rigc") : path;
}

std::string descriptorName(int fd) {
  if (fd == STDOUT_FILENO)
    return "standard output";
  if (fd == STDERR_FILENO)
    return "standard error";
  return "file descriptor " + std::to_string(fd);
}

bool writeAll(int fd, const std::string &data, int &error) {
  size_t done = 0;
  while (done < data.size()) {
    ssize_t n = ::write(fd, data.data() + done, data.size() - done);
    if (n < 0) {
      if (errno == EINTR)
        continue;
      error = errno;
      return false;
    }
    done += static_cast<size_t>(n);
  }
  return true;
}

/// Writes `data` to `fd` and closes it; a failed write or close is `why`.
bool writeAndClose(int fd, const std::string &data, std::string &why) {
  int error = 0;
  bool ok = writeAll(fd, data, error);
  if (::close(fd) != 0 && ok) {
    ok = false;
    error = errno;
  }
  if (!ok)
    why = "cannot write output file: " + std::string(std::strerror(error));
  return ok;
}

/// Follows `path` through symlinks to the name of the file it leads to,
/// which need not exist yet (a dangling link is written through too).
bool followLinks(std::string path, std::string &target, int &error) {
  for (int hops = 0; hops < 40; ++hops) {
    struct stat st;
    if (::lstat(path.c_str(), &st) != 0 || !S_ISLNK(st.st_mode)) {
      target = path;
      return true;
    }
    std::string link(static_cast<size_t>(st.st_size > 0 ? st.st_size : 0) + 256, '\0');
    ssize_t n = ::readlink(path.c_str(), link.data(), link.size());
    if (n < 0) {
      error = errno;
      return false;
    }
    link.resize(static_cast<size_t>(n));
    fs::path next(link);
    if (next.is_relative())
      next = fs::path(path).parent_path() / next;
    path = next.string();
  }
  error = ELOOP;
  return false;
}

/// What identifies a file for "is this output an input?": its device and
/// inode when it exists, else its absolute normalized path.
struct FileKey {
  bool exists = false;
  dev_t dev = 0;
  ino_t ino = 0;
  std::string path;
  bool operator==(const FileKey &o) const {
    return exists == o.exists && (exists ? dev == o.dev && ino == o.ino : path == o.path);
  }
};

FileKey keyOf(const std::string &path) {
  FileKey key;
  struct stat st;
  if (::stat(path.c_str(), &st) == 0) {
    key.exists = true;
    key.dev = st.st_dev;
    key.ino = st.st_ino;
    return key;
  }
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  key.path = p.lexically_normal().string();
  return key;
}

/// How one staged file is written.
struct Plan {
  enum class Kind { Descriptor, Straight, Replace } kind = Kind::Replace;
  int fd = -1;          ///< Descriptor
  std::string target;   ///< Replace: the file the path leads to
  bool exists = false;  ///< Replace: the target exists (a regular file)
  struct stat st {};    ///< Replace: the existing target
  std::string temp;     ///< Replace: the temporary file, once created
};

/// Classifies `path`; false with `why` set for what cannot be written.
bool planFor(const std::string &path, Plan &plan, std::string &why) {
  plan.fd = descriptorOf(path);
  if (plan.fd >= 0) {
    plan.kind = Plan::Kind::Descriptor;
    return true;
  }
  struct stat st;
  if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode)) {
    if (S_ISDIR(st.st_mode)) {
      why = "cannot open output file for writing: " + std::string(std::strerror(EISDIR));
      return false;
    }
    plan.kind = Plan::Kind::Straight;
    return true;
  }
  int error = 0;
  if (!followLinks(path, plan.target, error)) {
    why = "cannot open output file for writing: " + std::string(std::strerror(error));
    return false;
  }
  plan.kind = Plan::Kind::Replace;
  plan.exists = ::stat(plan.target.c_str(), &plan.st) == 0;
  if (plan.exists && ::access(plan.target.c_str(), W_OK) != 0) {
    why = "cannot open output file for writing: " + std::string(std::strerror(errno)) +
          " (rigc does not replace a file it may not write)";
    return false;
  }
  return true;
}

/// Creates the temporary file beside plan.target and fills it; it gets the
/// existing file's owner, group and mode, or the mode a new file would get.
bool writeTemporary(Plan &plan, const std::string &data, std::string &why) {
  fs::path target(plan.target);
  fs::path dir = target.parent_path();
  std::string pattern =
      (dir.empty() ? fs::path(".") : dir) / ("." + target.filename().string() + ".tmp-XXXXXX");
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  int fd = ::mkstemp(name.data()); // O_CREAT | O_EXCL, mode 0600
  if (fd < 0) {
    why = "cannot open output file for writing: " + std::string(std::strerror(errno));
    return false;
  }
  plan.temp = name.data();
  if (plan.exists) {
    if (plan.st.st_uid != ::geteuid() || plan.st.st_gid != ::getegid())
      if (::fchown(fd, plan.st.st_uid, plan.st.st_gid) != 0)
        (void)::fchown(fd, static_cast<uid_t>(-1), plan.st.st_gid); // the group, where allowed
    (void)::fchmod(fd, plan.st.st_mode & 07777);
  } else {
    mode_t mask = ::umask(0);
    ::umask(mask);
    (void)::fchmod(fd, 0666 & ~mask);
  }
  return writeAndClose(fd, data, why);
}

/// setStandardStreamsRedirected's switch.
bool standardStreamsRedirected = false;

/// Writes to std::cout or std::cerr (redirected by an in-process caller).
bool writeToStream(std::ostream &stream, const std::string &data, std::string &why) {
  if (stream.write(data.data(), static_cast<std::streamsize>(data.size())).flush())
    return true;
  why = std::string("cannot write to ") + (&stream == &std::cout ? "standard output" : "standard error");
  return false;
}

bool writeStraight(const std::string &path, Plan &plan, const std::string &data, std::string &why) {
  int error = 0;
  if (plan.kind == Plan::Kind::Descriptor) {
    if (standardStreamsRedirected && (plan.fd == STDOUT_FILENO || plan.fd == STDERR_FILENO))
      return writeToStream(plan.fd == STDOUT_FILENO ? std::cout : std::cerr, data, why);
    std::cout.flush(); // anything printed before comes first
    if (!writeAll(plan.fd, data, error)) {
      why = "cannot write to " + descriptorName(plan.fd) + ": " + std::strerror(error);
      return false;
    }
    return true;
  }
  int fd = ::open(path.c_str(), O_WRONLY | O_NOCTTY | O_CLOEXEC);
  if (fd < 0) {
    why = "cannot open output file for writing: " + std::string(std::strerror(errno));
    return false;
  }
  return writeAndClose(fd, data, why);
}

/// Directories to create for `path`, outermost first: the ones missing.
std::vector<fs::path> missingDirectories(const fs::path &path) {
  std::vector<fs::path> missing;
  std::error_code ec;
  for (fs::path p = path; !p.empty() && !fs::exists(p, ec); p = p.parent_path()) {
    missing.insert(missing.begin(), p);
    if (p == p.parent_path())
      break;
  }
  return missing;
}

} // namespace

bool OutputSet::commit(DiagnosticEngine &diag) {
  if (diag.errorCount() != 0)
    return false;
  std::vector<Plan> plans(files_.size());
  bool ok = true;
  for (size_t i = 0; i < files_.size(); ++i) {
    std::string why;
    if (!planFor(files_[i].path, plans[i], why)) {
      diag.errorInFile(displayName(files_[i].path), why);
      ok = false;
    }
  }
  if (!ok)
    return false;

  // No output may be an input, nor two outputs one file (devices excepted:
  // writing /dev/null twice destroys nothing).
  std::vector<std::string> inputs = diag.sources().filesRead();
  inputs.insert(inputs.end(), inputs_.begin(), inputs_.end());
  std::vector<std::pair<FileKey, std::string>> inputKeys;
  for (const std::string &in : inputs) {
    struct stat st;
    if (descriptorOf(in) < 0 && ::stat(in.c_str(), &st) == 0 && S_ISREG(st.st_mode))
      inputKeys.emplace_back(keyOf(in), in);
  }
  std::vector<FileKey> outputKeys(files_.size());
  for (size_t i = 0; i < files_.size(); ++i) {
    if (plans[i].kind != Plan::Kind::Replace)
      continue;
    outputKeys[i] = keyOf(plans[i].target);
    for (const auto &[key, name] : inputKeys)
      if (key == outputKeys[i]) {
        diag.errorInFile(files_[i].path, files_[i].flag + " names the input file '" + name +
                                             "'; rigc does not overwrite what it reads");
        ok = false;
        break;
      }
    for (size_t j = 0; j < i; ++j)
      if (plans[j].kind == Plan::Kind::Replace && outputKeys[j] == outputKeys[i]) {
        diag.errorInFile(files_[i].path, files_[i].flag + " names the same file as " +
                                             files_[j].flag + " ('" + files_[j].path + "')");
        ok = false;
        break;
      }
  }
  if (!ok)
    return false;

  // Directories, then every temporary file, then the straight writes, then
  // the renames: a failure before the renames leaves nothing behind.
  std::vector<fs::path> created;
  auto undo = [&] {
    for (Plan &p : plans)
      if (!p.temp.empty())
        ::unlink(p.temp.c_str());
    for (auto it = created.rbegin(); it != created.rend(); ++it)
      ::rmdir(it->c_str());
  };
  for (const Directory &d : directories_) {
    for (const fs::path &p : missingDirectories(d.path)) {
      std::error_code ec;
      if (!fs::create_directory(p, ec) && ec) {
        diag.errorInFile(d.path, "cannot create the " + d.flag + " directory: " + ec.message());
        undo();
        return false;
      }
      created.push_back(p);
    }
  }
  for (size_t i = 0; i < files_.size(); ++i) {
    std::string why;
    if (plans[i].kind == Plan::Kind::Replace && !writeTemporary(plans[i], files_[i].data, why)) {
      diag.errorInFile(files_[i].path, why);
      undo();
      return false;
    }
  }
  for (size_t i = 0; i < files_.size(); ++i) {
    std::string why;
    if (plans[i].kind != Plan::Kind::Replace &&
        !writeStraight(files_[i].path, plans[i], files_[i].data, why)) {
      diag.errorInFile(displayName(files_[i].path), why);
      undo();
      return false;
    }
  }
  for (size_t i = 0; i < files_.size(); ++i) {
    if (plans[i].kind != Plan::Kind::Replace)
      continue;
    if (::rename(plans[i].temp.c_str(), plans[i].target.c_str()) != 0) {
      diag.errorInFile(files_[i].path,
                       "cannot write output file: " + std::string(std::strerror(errno)));
      undo();
      return false;
    }
    plans[i].temp.clear();
  }
  return true;
}

void setStandardStreamsRedirected(bool redirected) { standardStreamsRedirected = redirected; }

bool writeOutputFile(const std::string &path, const std::string &data, DiagnosticEngine &diag,
                     const std::string &flag) {
  OutputSet outputs;
  outputs.add(path, data, flag);
  return outputs.commit(diag);
}

} // namespace rigc
