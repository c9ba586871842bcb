// Output files that are never half-written, never replace what is not a regular file, and never
// fail silently (docs/reliability.md "Output files"). Every file exactgrasp writes goes through
// here: -o, --certificates, --draw, the fuzz corpus and state files, and standard output.
//
// OutputFile(path):
//  * path names something that exists and is not a regular file (a device such as /dev/null, a
//    FIFO, a socket, a terminal), or one of /dev/stdout, /dev/stderr, /dev/fd/N, /proc/self/fd/N:
//    the bytes are written straight to it (no temporary, nothing is replaced);
//  * path is a symbolic link (a chain of them): its final target is written, atomically, as below;
//    the link itself stays;
//  * otherwise (a regular file, or nothing yet): the bytes go to a fresh temporary in the same
//    directory, created with mkstemp (O_EXCL: a planted name is never followed), named
//    ".NAME.PID.tmp-XXXXXX" within NAME_MAX (NAME cut as needed); commit() flushes it to disk
//    (fsync), gives it the replaced file's mode (or 0666 less the umask for a new file) and owner
//    where allowed, and renames it over the target. Until then the target is untouched; an
//    uncommitted OutputFile removes its temporary, and so does SIGINT/SIGTERM (see
//    install_output_signal_cleanup). SIGKILL leaves the temporary behind (nothing can run), never
//    a partial target; remove_stale_temporaries() deletes those of dead processes.
// Every failure is an OutputError naming the file and the reason (strerror).
#pragma once
#include <cstddef>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <string>
#include <string_view>

namespace exactgrasp {

// An output could not be written. The command line turns it into exit status 2 (no usage hint).
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A buffered streambuf over a file descriptor that remembers the first write error (errno) instead
// of losing it; writes after an error are dropped. EPIPE on a descriptor marked `pipe_signals`
// (standard output) ends the process as the SIGPIPE it stands for: quietly, status 128+13.
class FdStreamBuf : public std::streambuf {
 public:
  FdStreamBuf(int fd, std::string name, bool pipe_signals = false);
  ~FdStreamBuf() override;
  FdStreamBuf(const FdStreamBuf&) = delete;
  FdStreamBuf& operator=(const FdStreamBuf&) = delete;
  int error() const { return error_; }  // 0, or the errno of the first failed write
  const std::string& name() const { return name_; }  // for messages: a path, "standard output"
  bool flush_all();                     // writes out the buffer; false on error

 protected:
  int_type overflow(int_type ch) override;
  int sync() override;
  std::streamsize xsputn(const char* s, std::streamsize n) override;
  // tellp/seekp (a regular file: enumerate --format npy patches its header): flush, then lseek.
  pos_type seekoff(off_type off, std::ios_base::seekdir dir, std::ios_base::openmode) override;
  pos_type seekpos(pos_type pos, std::ios_base::openmode mode) override;

 private:
  bool write_out(const char* p, std::size_t n);
  int fd_;
  std::string name_;
  bool pipe_signals_;
  int error_ = 0;
  std::unique_ptr<char[]> buf_;
};

class OutputFile {
 public:
  explicit OutputFile(std::string path);  // OutputError if it cannot be opened
  ~OutputFile();                          // uncommitted: the temporary is removed
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  std::ostream& stream() { return os_; }
  // Writes everything out and puts the file in place; OutputError with the reason on failure.
  void commit();
  bool writes_through() const { return through_; }
  const std::string& path() const { return path_; }

 private:
  void fail(const std::string& what, int err);
  std::string path_;    // as given (for messages)
  std::string target_;  // what is replaced (symbolic links followed)
  std::string tmp_;     // "" when writing through
  int fd_ = -1;
  bool through_ = false, committed_ = false, exists_ = false;
  unsigned mode_ = 0, uid_ = 0, gid_ = 0;
  int slot_ = -1;  // in the signal-cleanup registry
  FdStreamBuf* buf_ = nullptr;
  std::ostream os_;
};

// `bytes` as the whole content of `path`, through an OutputFile.
void write_file_atomic(const std::string& path, std::string_view bytes);

// "cannot write 'PATH': REASON" for errno `err`.
std::string write_error_message(const std::string& path, int err);

// Throws an OutputError (naming the file and the reason when `os` writes through an FdStreamBuf)
// if `os` has failed. For long outputs: stop at the first failed write, not at the end.
void check_stream(std::ostream& os);

// SIGINT and SIGTERM remove the temporaries of every uncommitted OutputFile, then end the process
// by the same signal (status 128+N). Call once, early, from main. A program that handles these
// signals itself (fuzz) lets its OutputFiles unwind instead.
void install_output_signal_cleanup();

// Removes DIR's temporaries (".NAME.PID.tmp-XXXXXX") whose process PID no longer exists: what a
// SIGKILL or power loss left behind. Returns how many were removed.
std::size_t remove_stale_temporaries(const std::string& dir);

// Whether a directory entry name is one of our temporaries.
bool is_output_temporary(std::string_view name);

}  // namespace exactgrasp
