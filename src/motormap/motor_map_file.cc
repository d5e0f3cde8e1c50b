// The motor map's files: its versioned binary file (Save, Load, Parse, LoadInto) and its
// CSV export. The learning rule is in motor_map.cc.
#include "motormap/motor_map.h"

#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/atomic_file.h"

namespace mmc::motormap {
namespace {

// File layout (little-endian), version 3:
//   char[8] "MOTORMAP"; u32 version; u32 rows, cols, n_in, n_out
//   u64 L; L bytes: the MotorMapParams as YAML
//   u64 P; P bytes: the provenance, YAML text (version 3; earlier versions have none)
//   i64 iteration, epoch, updates; f64 eta_in_now, eta_out_now, radius_now; u32 mode
//   u64 M; M bytes: the random engine's state (std::mt19937_64 text form)
//   f64[size n_in] w_in; f64[size n_out] w_out; f64[size] baselines; f64[size] gains
//   f64[phase_bins] the phase credit's means (version 2; version 1 has none)
//   u64 FNV-1a hash of every byte before it
constexpr char kMagic[8] = {'M', 'O', 'T', 'O', 'R', 'M', 'A', 'P'};
constexpr std::uint32_t kVersion = 3;
constexpr std::uint32_t kOldestVersion = 1;

class Writer {
 public:
  template <class T>
  void Put(const T& x) {
    const char* p = reinterpret_cast<const char*>(&x);
    buf_.insert(buf_.end(), p, p + sizeof(T));
  }
  void PutBytes(const std::string& s) {
    Put<std::uint64_t>(s.size());
    buf_.insert(buf_.end(), s.begin(), s.end());
  }
  void PutDoubles(const double* x, std::size_t n) {
    const char* p = reinterpret_cast<const char*>(x);
    buf_.insert(buf_.end(), p, p + n * sizeof(double));
  }
  std::vector<char>& buffer() { return buf_; }

 private:
  std::vector<char> buf_;
};

class Reader {
 public:
  Reader(const std::vector<char>& buf, std::string path) : buf_(buf), path_(std::move(path)) {}
  template <class T>
  T Get(const char* what) {
    Need(sizeof(T), what);
    T x;
    std::memcpy(&x, buf_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return x;
  }
  std::string GetBytes(const char* what) {
    const auto n = Get<std::uint64_t>(what);
    Need(n, what);
    std::string s(buf_.data() + pos_, n);
    pos_ += n;
    return s;
  }
  void GetDoubles(double* x, std::size_t n, const char* what) {
    Need(n * sizeof(double), what);
    if (n == 0) return;  // an empty vector's data() may be null, which memcpy must not get
    std::memcpy(x, buf_.data() + pos_, n * sizeof(double));
    pos_ += n * sizeof(double);
  }
  std::size_t pos() const { return pos_; }
  [[noreturn]] void Fail(const std::string& why) const {
    throw std::runtime_error(path_ + ": " + why);
  }

 private:
  void Need(std::size_t n, const char* what) const {
    if (n > buf_.size() - pos_) {
      Fail(std::string("truncated: the file ends inside '") + what + "' (" +
           std::to_string(buf_.size()) + " bytes)");
    }
  }
  const std::vector<char>& buf_;
  std::string path_;
  std::size_t pos_ = 0;
};

}  // namespace

void MotorMap::Save(const std::string& path) const {
  Writer w;
  for (char c : kMagic) w.Put(c);
  w.Put(kVersion);
  for (int d : {params_.rows, params_.cols, params_.n_in, params_.n_out}) {
    w.Put(static_cast<std::uint32_t>(d));
  }
  w.PutBytes(YAML::Dump(SaveParams(params_)));
  w.PutBytes(provenance_);
  w.Put<std::int64_t>(iteration_);
  w.Put<std::int64_t>(epoch_);
  w.Put<std::int64_t>(updates_);
  w.Put(eta_in_now_);
  w.Put(eta_out_now_);
  w.Put(radius_now_);
  w.Put(static_cast<std::uint32_t>(mode_));
  std::ostringstream rng;
  rng << rng_;
  w.PutBytes(rng.str());
  w.PutDoubles(w_in_.data(), w_in_.size());
  w.PutDoubles(w_out_.data(), w_out_.size());
  w.PutDoubles(baseline_.data(), baseline_.size());
  w.PutDoubles(gain_.data(), gain_.size());
  w.PutDoubles(phase_mean_.data(), phase_mean_.size());
  w.Put(Fnv1a(w.buffer().data(), w.buffer().size()));

  WriteFileAtomically(path, std::string(w.buffer().data(), w.buffer().size()));
}

MotorMap MotorMap::Load(const std::string& path) {
  if (const std::string problem = FileProblem(path); !problem.empty()) {
    throw std::runtime_error((path.empty() ? "''" : path) + ": " + problem + " (a motor map file was expected)");
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) throw std::runtime_error(path + ": cannot open motor map file");
  return Parse(std::string((std::istreambuf_iterator<char>(f)), {}), path);
}

MotorMap MotorMap::Parse(const std::string& bytes, const std::string& path) {
  const std::vector<char> buf(bytes.begin(), bytes.end());
  Reader r(buf, path);

  char magic[8];
  for (char& c : magic) c = r.Get<char>("magic");
  if (std::memcmp(magic, kMagic, sizeof(kMagic)) != 0) r.Fail("not a motor map file (bad magic)");
  const auto version = r.Get<std::uint32_t>("version");
  if (version < kOldestVersion || version > kVersion) {
    r.Fail("unsupported format version " + std::to_string(version) + " (this build reads " +
           std::to_string(kOldestVersion) + " to " + std::to_string(kVersion) + ")");
  }
  if (buf.size() < sizeof(std::uint64_t)) r.Fail("truncated");
  const std::size_t body = buf.size() - sizeof(std::uint64_t);
  std::uint64_t stored;
  std::memcpy(&stored, buf.data() + body, sizeof(stored));
  if (stored != Fnv1a(buf.data(), body)) r.Fail("corrupt or truncated (checksum mismatch)");

  std::uint32_t dims[4];
  for (auto& d : dims) d = r.Get<std::uint32_t>("dimensions");
  MotorMapParams params;
  try {
    params = LoadParams<MotorMapParams>(YAML::Load(r.GetBytes("parameters")), path);
  } catch (const YAML::Exception& e) {
    r.Fail(std::string("corrupt parameters: ") + e.what());
  }
  if (params.rows != int(dims[0]) || params.cols != int(dims[1]) || params.n_in != int(dims[2]) ||
      params.n_out != int(dims[3])) {
    r.Fail("the header's dimensions disagree with its parameters");
  }
  std::string provenance;
  if (version >= 3) provenance = r.GetBytes("provenance");
  // before allocating: the weights these dimensions need must be in the file
  const std::size_t neurons = std::size_t(params.rows) * std::size_t(params.cols);
  if (neurons * std::size_t(params.n_in + params.n_out + 2) * sizeof(double) > body - r.pos()) {
    r.Fail("truncated: too short for a " + std::to_string(params.rows) + "x" +
           std::to_string(params.cols) + " map");
  }
  MotorMap m(params);
  m.provenance_ = std::move(provenance);
  m.iteration_ = r.Get<std::int64_t>("iteration");
  m.epoch_ = r.Get<std::int64_t>("epoch");
  m.updates_ = r.Get<std::int64_t>("updates");
  m.eta_in_now_ = r.Get<double>("eta_in_now");
  m.eta_out_now_ = r.Get<double>("eta_out_now");
  m.radius_now_ = r.Get<double>("radius_now");
  const auto mode = r.Get<std::uint32_t>("mode");
  if (mode > static_cast<std::uint32_t>(Mode::kNeverEnding)) r.Fail("invalid mode");
  m.mode_ = static_cast<Mode>(mode);
  std::istringstream rng(r.GetBytes("random state"));
  rng >> m.rng_;
  if (!rng) r.Fail("corrupt random state");
  r.GetDoubles(m.w_in_.data(), m.w_in_.size(), "input weights");
  for (int i = 0; i < m.size(); ++i) m.RefreshSearch(i);
  r.GetDoubles(m.w_out_.data(), m.w_out_.size(), "output weights");
  r.GetDoubles(m.baseline_.data(), m.baseline_.size(), "baselines");
  r.GetDoubles(m.gain_.data(), m.gain_.size(), "gains");
  if (version >= 2) r.GetDoubles(m.phase_mean_.data(), m.phase_mean_.size(), "phase means");
  if (r.pos() != body) r.Fail("unexpected bytes after the weights");
  if (!m.w_in_.allFinite() || !m.w_out_.allFinite() || !m.baseline_.allFinite() ||
      !m.gain_.allFinite() || !m.phase_mean_.allFinite()) {
    r.Fail("weights contain NaN or infinity");
  }
  return m;
}

void MotorMap::LoadInto(const std::string& path) {
  MotorMap m = Load(path);
  if (m.params_.rows != params_.rows || m.params_.cols != params_.cols ||
      m.params_.n_in != params_.n_in || m.params_.n_out != params_.n_out) {
    std::ostringstream s;
    s << path << ": the map is " << m.params_.rows << "x" << m.params_.cols << " with "
      << m.params_.n_in << " inputs and " << m.params_.n_out << " outputs; expected "
      << params_.rows << "x" << params_.cols << " with " << params_.n_in << " and "
      << params_.n_out;
    throw std::runtime_error(s.str());
  }
  const MotorMapParams mine = params_;
  *this = std::move(m);
  Configure(mine);
}

void MotorMap::ExportCsv(const std::string& path) const {
  AtomicFile file(path);
  std::ofstream& f = file.stream();
  f.precision(9);
  f << "neuron,row,col";
  for (int k = 0; k < params_.n_in; ++k) f << ",in_" << k;
  for (int k = 0; k < params_.n_out; ++k) f << ",out_" << k;
  f << ",baseline,gain\n";
  for (int i = 0; i < size(); ++i) {
    f << i << "," << i / params_.cols << "," << i % params_.cols;
    for (int k = 0; k < params_.n_in; ++k) f << "," << w_in_(i, k);
    for (int k = 0; k < params_.n_out; ++k) f << "," << w_out_(i, k);
    f << "," << baseline_[i] << "," << gain_[i] << "\n";
  }
  file.Commit();
}

}  // namespace mmc::motormap
