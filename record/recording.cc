#include "record/recording.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <array>
#include <bit>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <memory>

namespace graspsim::record {

static_assert(std::endian::native == std::endian::little, "recordings are written little-endian");

namespace {

constexpr char kMagic[8] = {'G', 'S', 'R', 'E', 'C', '\r', '\n', '\x1a'};
constexpr std::size_t kBlockBytes = 256 << 10;       // raw bytes per block: what a crash may lose
constexpr uint32_t kMaxBlockBytes = 64u << 20;       // raw bytes per block when reading
constexpr uint32_t kMaxHeaderBytes = 16u << 20;
constexpr uint64_t kMaxRecordingBytes = 4ull << 30;  // decoded, over all blocks
constexpr int64_t kMaxDimension = 1 << 20;           // nq, nv, nu

template <class T>
void put(std::string& out, T value) {
  char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  out.append(bytes, sizeof(T));
}

void writeAll(int fd, const std::string& bytes, const std::string& file) {
  std::size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(file + ": error: cannot write the recording: " + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
}

}  // namespace

RecordingWriter::RecordingWriter(const std::string& file, const nlohmann::json& header)
    : file_(file),
      nq_(header.at("nq").get<std::size_t>()),
      nv_(header.at("nv").get<std::size_t>()),
      nu_(header.at("nu").get<std::size_t>()),
      previous_(nq_ + nv_ + nu_, 0) {
  fd_ = ::open(file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(file + ": error: cannot create the recording: " + std::strerror(errno));
  std::string head(kMagic, sizeof kMagic);
  const std::string text = header.dump();
  put<uint32_t>(head, kFormatVersion);
  put<uint32_t>(head, static_cast<uint32_t>(text.size()));
  head += text;
  writeAll(fd_, head, file_);
  written_ = head.size();
}

RecordingWriter::~RecordingWriter() {
  if (fd_ < 0) return;
  try {
    flush();
  } catch (const std::exception&) {
    // close() is where a caller learns of write errors; a destructor must not throw.
  }
  ::close(fd_);
}

void RecordingWriter::step(const StepState& s) {
  // One resize and plain copies: this runs at every control step.
  if (s.qpos.size() != nq_ || s.qvel.size() != nv_ || s.ctrl.size() != nu_) {
    throw std::invalid_argument(file_ + ": a state of " + std::to_string(s.qpos.size()) + "/" +
                                std::to_string(s.qvel.size()) + "/" + std::to_string(s.ctrl.size()) +
                                " values for a header of nq/nv/nu " + std::to_string(nq_) + "/" +
                                std::to_string(nv_) + "/" + std::to_string(nu_));
  }
  const std::size_t values = nq_ + nv_ + nu_;
  std::size_t at = raw_.size();
  raw_.resize(at + 1 + 16 + 8 * values + 2 * 14);
  char* out = raw_.data();
  const auto copy = [&](const void* v, std::size_t n) {
    std::memcpy(out + at, v, n);
    at += n;
  };
  out[at++] = 'S';
  copy(&s.step, 8);
  copy(&s.time, 8);
  std::size_t i = 0;
  for (const std::vector<double>* v : {&s.qpos, &s.qvel, &s.ctrl}) {
    for (double x : *v) {
      const uint64_t bits = std::bit_cast<uint64_t>(x);
      const uint64_t delta = bits ^ previous_[i];
      previous_[i++] = bits;
      copy(&delta, 8);
    }
  }
  for (const PadState& p : s.pads) {
    copy(&p.contacts, 2);
    copy(&p.geom, 4);
    copy(&p.normal_force, 8);
  }
  if (raw_.size() >= kBlockBytes) flush();
}

void RecordingWriter::event(const nlohmann::json& e) {
  const std::string text = e.dump();
  raw_.push_back('E');
  put<uint32_t>(raw_, static_cast<uint32_t>(text.size()));
  raw_ += text;
  if (raw_.size() >= kBlockBytes) flush();
}

void RecordingWriter::flush() {
  if (raw_.empty()) return;
  std::unique_ptr<ZSTD_CCtx, decltype(&ZSTD_freeCCtx)> cctx(ZSTD_createCCtx(), ZSTD_freeCCtx);
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_compressionLevel, 1);  // fastest: the episode waits for it
  ZSTD_CCtx_setParameter(cctx.get(), ZSTD_c_checksumFlag, 1);
  std::string block;
  put<uint32_t>(block, static_cast<uint32_t>(raw_.size()));
  put<uint32_t>(block, 0);  // the compressed size, filled in below
  const std::size_t bound = ZSTD_compressBound(raw_.size());
  block.resize(8 + bound);
  const std::size_t n = ZSTD_compress2(cctx.get(), block.data() + 8, bound, raw_.data(), raw_.size());
  if (ZSTD_isError(n)) throw std::runtime_error(file_ + ": error: zstd: " + ZSTD_getErrorName(n));
  block.resize(8 + n);
  const uint32_t compressed = static_cast<uint32_t>(n);
  std::memcpy(block.data() + 4, &compressed, 4);
  raw_.clear();
  try {
    writeAll(fd_, block, file_);
  } catch (const std::runtime_error&) {
    // Cut a torn block off, so that the file ends after its last whole block: an incomplete
    // recording that reads, not a corrupt one.
    if (::ftruncate(fd_, static_cast<off_t>(written_)) != 0) {
      // Nothing more to do: the reader names the torn block's offset.
    }
    throw;
  }
  written_ += block.size();
}

void RecordingWriter::close() {
  if (closed_) return;
  event({{"type", "end"}});
  flush();
  closed_ = true;
  // No fsync: what a crash of graspsim must not lose is in the kernel already; an fsync cost
  // more than the rest of the recording on this VM.
}

namespace {

// Reads little-endian values from a byte range, failing with the file offset of the record.
class Cursor {
 public:
  Cursor(const std::string& bytes, std::size_t pos, const std::string& where) : b_(bytes), pos_(pos), where_(where) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  std::string take(std::size_t n) {
    need(n);
    std::string s = b_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool done() const { return pos_ >= b_.size(); }
  std::size_t pos() const { return pos_; }

 private:
  void need(std::size_t n) const {
    if (b_.size() - pos_ < n) throw RecordingError(where_ + ": a record is cut short at byte " + std::to_string(pos_) + " of the block");
  }
  const std::string& b_;
  std::size_t pos_;
  std::string where_;
};

std::string at(const std::string& file, uint64_t offset) {
  return file + ": error: at byte " + std::to_string(offset);
}

}  // namespace

namespace {

// The records of one decoded block into `rec`: states (each value XORed with the one before it
// at its index, in `previous`) and events; `where` names the block's offset in messages.
void decodeBlock(const std::string& raw, const std::string& where, const std::array<std::size_t, 3>& dims,
                 std::vector<uint64_t>& previous, Recording& rec) {
  Cursor c(raw, 0, where);
  while (!c.done()) {
    if (rec.complete) throw RecordingError(where + ": a record after the end record");
    const char kind = c.get<char>();
    if (kind == 'S') {
      StepState s;
      s.step = c.get<int64_t>();
      s.time = c.get<double>();
      std::size_t i = 0;
      for (auto [v, size] : {std::pair{&s.qpos, dims[0]}, std::pair{&s.qvel, dims[1]}, std::pair{&s.ctrl, dims[2]}}) {
        v->resize(size);
        for (double& x : *v) {
          previous[i] ^= c.get<uint64_t>();
          x = std::bit_cast<double>(previous[i++]);
        }
      }
      for (PadState& p : s.pads) {
        p.contacts = c.get<uint16_t>();
        p.geom = c.get<int32_t>();
        p.normal_force = c.get<double>();
      }
      rec.steps.push_back(std::move(s));
    } else if (kind == 'E') {
      const std::size_t at_byte = c.pos();
      const uint32_t size = c.get<uint32_t>();
      const std::string text = c.take(size);
      try {
        nlohmann::json e = nlohmann::json::parse(text);
        if (!e.is_object() || !e.contains("type") || !e["type"].is_string()) throw std::runtime_error("no type");
        rec.complete = e["type"] == "end";
        rec.events.push_back(std::move(e));
      } catch (const std::exception& e) {
        throw RecordingError(where + ": the event at byte " + std::to_string(at_byte) +
                             " of the block is not an event: " + e.what());
      }
    } else {
      throw RecordingError(where + ": an unknown record kind at byte " + std::to_string(c.pos() - 1) +
                           " of the block");
    }
  }
}

Recording readFrom(std::istream& in, const std::string& file) {
  const auto readExactly = [&](std::size_t n, uint64_t offset, const char* what) {
    std::string s(n, '\0');
    in.read(s.data(), static_cast<std::streamsize>(n));
    if (static_cast<std::size_t>(in.gcount()) != n) {
      throw RecordingError(at(file, offset) + ": truncated: " + what + " needs " + std::to_string(n) + " bytes, " +
                           std::to_string(in.gcount()) + " are left");
    }
    return s;
  };

  Recording rec;
  std::string head = readExactly(16, 0, "the file header");
  if (std::memcmp(head.data(), kMagic, sizeof kMagic) != 0) {
    throw RecordingError(at(file, 0) + ": not a graspsim recording (bad magic)");
  }
  uint32_t version = 0, header_bytes = 0;
  std::memcpy(&version, head.data() + 8, 4);
  std::memcpy(&header_bytes, head.data() + 12, 4);
  if (version > kFormatVersion) {
    throw RecordingError(at(file, 8) + ": format version " + std::to_string(version) +
                         " is newer than this graspsim reads (" + std::to_string(kFormatVersion) +
                         "): use a newer graspsim");
  }
  if (version == 0) throw RecordingError(at(file, 8) + ": format version 0 is not a version");
  if (header_bytes > kMaxHeaderBytes) {
    throw RecordingError(at(file, 12) + ": a header of " + std::to_string(header_bytes) + " bytes is beyond the " +
                         std::to_string(kMaxHeaderBytes) + " allowed");
  }
  const std::string header_text = readExactly(header_bytes, 16, "the JSON header");
  try {
    rec.header = nlohmann::json::parse(header_text);
  } catch (const nlohmann::json::exception& e) {
    throw RecordingError(at(file, 16) + ": the header is not JSON: " + e.what());
  }
  int64_t dims[3];
  const char* names[3] = {"nq", "nv", "nu"};
  for (int i = 0; i < 3; ++i) {
    const nlohmann::json* d = rec.header.is_object() && rec.header.contains(names[i]) ? &rec.header[names[i]] : nullptr;
    if (d == nullptr || !d->is_number_integer() || d->get<int64_t>() < 0 || d->get<int64_t>() > kMaxDimension) {
      throw RecordingError(at(file, 16) + ": the header's '" + names[i] + "' is missing or not a count in [0, " +
                           std::to_string(kMaxDimension) + "]");
    }
    dims[i] = d->get<int64_t>();
  }
  const std::size_t nq = static_cast<std::size_t>(dims[0]), nv = static_cast<std::size_t>(dims[1]),
                    nu = static_cast<std::size_t>(dims[2]);
  std::vector<uint64_t> previous(nq + nv + nu, 0);

  uint64_t offset = 16 + header_bytes, decoded = 0;
  std::unique_ptr<ZSTD_DCtx, decltype(&ZSTD_freeDCtx)> dctx(ZSTD_createDCtx(), ZSTD_freeDCtx);
  while (in.peek() != std::char_traits<char>::eof()) {
    if (rec.complete) throw RecordingError(at(file, offset) + ": data after the end record");
    const std::string sizes = readExactly(8, offset, "a block's sizes");
    uint32_t raw_bytes = 0, compressed_bytes = 0;
    std::memcpy(&raw_bytes, sizes.data(), 4);
    std::memcpy(&compressed_bytes, sizes.data() + 4, 4);
    if (raw_bytes == 0 || raw_bytes > kMaxBlockBytes || compressed_bytes > ZSTD_compressBound(raw_bytes)) {
      throw RecordingError(at(file, offset) + ": a block declares " + std::to_string(raw_bytes) + " bytes from " +
                           std::to_string(compressed_bytes) + " compressed, beyond what a block can hold");
    }
    decoded += raw_bytes;
    if (decoded > kMaxRecordingBytes) {
      throw RecordingError(at(file, offset) + ": the recording decodes to more than " +
                           std::to_string(kMaxRecordingBytes >> 30) + " GiB");
    }
    const std::string compressed = readExactly(compressed_bytes, offset + 8, "a block");
    std::string raw(raw_bytes, '\0');
    const std::size_t n = ZSTD_decompressDCtx(dctx.get(), raw.data(), raw.size(), compressed.data(), compressed.size());
    if (ZSTD_isError(n) || n != raw_bytes) {
      throw RecordingError(at(file, offset) + ": a corrupt block: " +
                           (ZSTD_isError(n) ? std::string("zstd: ") + ZSTD_getErrorName(n)
                                            : std::to_string(n) + " bytes decoded, " + std::to_string(raw_bytes) +
                                                  " declared"));
    }
    decodeBlock(raw, at(file, offset), {nq, nv, nu}, previous, rec);
    offset += 8 + compressed_bytes;
  }
  return rec;
}

}  // namespace

Recording readRecording(const std::string& file) {
  struct stat st {};
  if (::stat(file.c_str(), &st) != 0) {
    throw RecordingError(file + ": error: cannot read the recording: " + std::strerror(errno));
  }
  if (!S_ISREG(st.st_mode)) throw RecordingError(file + ": error: not a regular file");
  std::ifstream in(file, std::ios::binary);
  if (!in) throw RecordingError(file + ": error: cannot read the recording");
  return readFrom(in, file);
}

Recording parseRecording(const std::string& bytes, const std::string& name) {
  std::istringstream in(bytes);
  return readFrom(in, name);
}

}  // namespace graspsim::record
