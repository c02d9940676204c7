#include "benchmark/run_wire.h"

#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace swarmform::benchmark {

namespace {

// Format tag: bumped whenever the layout below changes.
constexpr std::uint32_t kWireVersion = 2;  // 2: the registered metrics after the figures

class WireWriter {
 public:
  void u64(std::uint64_t v) { raw(&v, sizeof v); }
  void f64(double v) { raw(&v, sizeof v); }
  void str(const std::string& s) {
    u64(s.size());
    out_ += s;
  }
  std::string take() { return std::move(out_); }

 private:
  void raw(const void* p, std::size_t n) { out_.append(static_cast<const char*>(p), n); }
  std::string out_;
};

class WireReader {
 public:
  explicit WireReader(const std::string& in) : in_(in) {}
  std::uint64_t u64() {
    std::uint64_t v;
    raw(&v, sizeof v);
    return v;
  }
  double f64() {
    double v;
    raw(&v, sizeof v);
    return v;
  }
  std::string str() {
    const std::uint64_t n = u64();
    need(n);
    std::string s = in_.substr(pos_, n);
    pos_ += n;
    return s;
  }
  bool atEnd() const { return pos_ == in_.size(); }

 private:
  void need(std::uint64_t n) const {
    if (n > in_.size() - pos_) throw std::runtime_error("run message truncated");
  }
  void raw(void* p, std::size_t n) {
    need(n);
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
  }
  const std::string& in_;
  std::size_t pos_ = 0;
};

}  // namespace

std::string encodeRunRow(const RunRow& row) {
  WireWriter w;
  w.u64(kWireVersion);
  w.u64(row.run);
  w.u64(row.seed);
  for (const std::string* s : {&row.scenario, &row.planner, &row.planner_type, &row.planner_params, &row.version,
                               &row.status, &row.plan_status, &row.error})
    w.str(*s);
  w.u64(row.success ? 1 : 0);
  w.u64(row.fig.size());
  for (double v : row.fig) w.f64(v);
  w.u64(row.plugin.size());
  for (double v : row.plugin) w.f64(v);
  w.u64(row.progress.size());
  for (const ProgressSample& p : row.progress)
    for (double v : p) w.f64(v);
  return w.take();
}

RunRow decodeRunRow(const std::string& bytes) {
  WireReader r(bytes);
  if (r.u64() != kWireVersion) throw std::runtime_error("run message of another format version");
  RunRow row;
  row.run = r.u64();
  row.seed = r.u64();
  for (std::string* s : {&row.scenario, &row.planner, &row.planner_type, &row.planner_params, &row.version,
                         &row.status, &row.plan_status, &row.error})
    *s = r.str();
  row.success = r.u64() != 0;
  if (r.u64() != row.fig.size()) throw std::runtime_error("run message with another figure count");
  for (double& v : row.fig) v = r.f64();
  const std::uint64_t plugin = r.u64();
  if (plugin > bytes.size() / sizeof(double)) throw std::runtime_error("run message truncated");
  row.plugin.resize(plugin);
  for (double& v : row.plugin) v = r.f64();
  const std::uint64_t samples = r.u64();
  // Each sample needs its bytes: a corrupt count fails here instead of allocating without bound.
  if (samples > bytes.size() / sizeof(ProgressSample)) throw std::runtime_error("run message truncated");
  row.progress.resize(samples);
  for (ProgressSample& p : row.progress)
    for (double& v : p) v = r.f64();
  if (!r.atEnd()) throw std::runtime_error("run message has trailing bytes");
  return row;
}

}  // namespace swarmform::benchmark
