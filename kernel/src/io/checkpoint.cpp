#include "io/checkpoint.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "io/binary_io.hpp"
#include "io/os_file.hpp"
#include "model/derived.hpp"

namespace shearcell {

namespace {

// State file header, fixed layout (docs/data-format.md section 4).
constexpr char kMagic[16] = {'s', 'h', 'e', 'a', 'r', 'c', 'e', 'l', 'l', '-', 'c', 'k', 'p', 't', '\n', '\0'};
constexpr std::uint32_t kVersion = 3;
constexpr std::uint32_t kByteOrder = 0x01020304;
constexpr std::size_t kRevisionBytes = 64;
struct Header {
  char magic[16];
  std::uint32_t version, byte_order;
  std::uint64_t payload_bytes, data_len;
  std::uint8_t config_sha[32], payload_sha[32], data_sha[32];
  char revision[kRevisionBytes];
  std::uint8_t header_sha[32];  // of every byte above
};
static_assert(sizeof(Header) == 232, "the header layout is part of the file format");
constexpr std::size_t kHashed = offsetof(Header, header_sha);
constexpr std::uint32_t kRecordMagic = 0x44504b43;  // "CKPD" little-endian

std::string state_path(const std::string& out) { return out + ".ckpt"; }
std::string data_path(const std::string& out) { return out + ".ckpt.data"; }

Sha256::Digest digest_of(const std::uint8_t (&a)[32]) {
  Sha256::Digest d;
  std::memcpy(d.data(), a, 32);
  return d;
}

std::string revision_text(const char (&r)[kRevisionBytes]) { return std::string(r, strnlen(r, kRevisionBytes)); }

// One contact row as 25 packed bytes (no struct padding in the file).
void put_contacts(ByteWriter& b, const std::vector<ContactRow>& v, std::size_t from) {
  b.pod<std::uint64_t>(v.size() - from);
  for (std::size_t k = from; k < v.size(); ++k) {
    const ContactRow& r = v[k];
    b.pod(r.i);
    b.pod(r.j);
    b.pod(r.kind);
    b.pod(r.nx);
    b.pod(r.ny);
    b.pod(r.fn);
    b.pod(r.ft);
  }
}
constexpr std::size_t kContactBytes = 4 + 4 + 1 + 4 * 4;

void get_contacts(ByteReader& r, std::vector<ContactRow>& v, std::size_t disks) {
  const auto n = r.pod<std::uint64_t>("contacts");
  if (n > r.left() / kContactBytes) r.fail("contacts: " + std::to_string(n) + " rows, more than the bytes left");
  v.reserve(v.size() + static_cast<std::size_t>(n));
  for (std::uint64_t k = 0; k < n; ++k) {
    ContactRow c;
    c.i = r.pod<std::int32_t>("contact i");
    c.j = r.pod<std::int32_t>("contact j");
    c.kind = r.pod<std::int8_t>("contact kind");
    c.nx = r.pod<float>("contact normal");
    c.ny = r.pod<float>("contact normal");
    c.fn = r.pod<float>("contact fn");
    c.ft = r.pod<float>("contact ft");
    if (c.i < 0 || static_cast<std::size_t>(c.i) >= disks || c.kind < 0 || c.kind >= static_cast<int>(kPartnerKinds.size()) || c.j < 0)
      r.fail("contact row " + std::to_string(v.size()) + " names disk " + std::to_string(c.i) + ", kind " +
             std::to_string(c.kind) + ": out of range");
    v.push_back(c);
  }
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& from) {
  to.insert(to.end(), from.begin(), from.end());
}

// Indices of a CSR table: start[0] = 0, non-decreasing, start.back() = entries; every
// entry < limit.
void check_csr(ByteReader& r, const char* what, const std::vector<std::int32_t>& start,
               const std::vector<std::int32_t>& items, std::size_t rows, std::size_t limit) {
  if (start.empty() && items.empty()) return;
  if (start.size() != rows + 1) r.fail(std::string(what) + ": " + std::to_string(start.size()) + " row starts, expected " + std::to_string(rows + 1));
  if (start[0] != 0) r.fail(std::string(what) + ": does not start at 0");
  for (std::size_t i = 0; i < rows; ++i)
    if (start[i + 1] < start[i]) r.fail(std::string(what) + ": row starts decrease at row " + std::to_string(i));
  if (static_cast<std::size_t>(start[rows]) != items.size())
    r.fail(std::string(what) + ": " + std::to_string(items.size()) + " entries, the row starts say " + std::to_string(start[rows]));
  for (std::int32_t v : items)
    if (v < 0 || static_cast<std::size_t>(v) >= limit) r.fail(std::string(what) + ": entry " + std::to_string(v) + " out of range");
}

void check_indices(ByteReader& r, const char* what, const std::vector<std::int32_t>& v, std::size_t limit) {
  for (std::int32_t x : v)
    if (x < 0 || static_cast<std::size_t>(x) >= limit) r.fail(std::string(what) + ": index " + std::to_string(x) + " out of range");
}

long long hist_size(bool history, std::size_t n) { return history ? static_cast<long long>(n) : 0; }

}  // namespace

CheckpointShape checkpoint_shape(const World& w, std::size_t integrator_state, long max_step, std::size_t max_snaps,
                                 std::size_t max_obs, const std::string& revision) {
  CheckpointShape s;
  s.disks = w.d.n;
  s.bumps = w.b.n;
  s.history = needs_history(w.cfg);
  s.contacts = w.cfg.write_contacts;
  s.integrator_state = integrator_state;
  s.max_step = max_step;
  s.max_snaps = max_snaps;
  s.max_obs = max_obs;
  const std::string cfg = w.cfg.resolved.dump();
  s.config_hash = Sha256::of(cfg.data(), cfg.size());
  s.revision = revision;
  return s;
}

void write_checkpoint(const std::string& out, const World& w, const OutputBuffers& buf,
                      const std::vector<double>& integrator_state, const Sha256::Digest& config_hash,
                      const std::string& revision, CheckpointCursor& cur) {
  const std::string data = data_path(out), state = state_path(out), tmp = out + ".ckpt.tmp";
  const std::size_t N = w.d.n, S = buf.snap_step.size(), O = buf.obs.size();
  // 1. The data record: what was recorded since the last checkpoint.
  {
    ByteWriter b;
    b.pod(kRecordMagic);
    b.pod<std::uint64_t>(S - cur.flushed_snaps);
    b.pod<std::uint64_t>(O - cur.flushed_obs);
    b.vec(buf.snap_step, cur.flushed_snaps, S);
    b.vec(buf.snap_time, cur.flushed_snaps, S);
    b.vec(buf.pos, 2 * N * cur.flushed_snaps, 2 * N * S);
    b.vec(buf.vel, 2 * N * cur.flushed_snaps, 2 * N * S);
    b.vec(buf.spin, N * cur.flushed_snaps, N * S);
    // With contacts, contact_offset has one entry per snapshot after its leading 0.
    const bool contacts = w.cfg.write_contacts;
    const std::size_t c0 = contacts ? static_cast<std::size_t>(buf.contact_offset[cur.flushed_snaps]) : 0;
    if (contacts) b.vec(buf.contact_offset, cur.flushed_snaps + 1, S + 1);
    else b.pod<std::uint64_t>(0);
    put_contacts(b, buf.contacts, c0);
    b.vec(buf.obs_step, cur.flushed_obs, O);
    b.vec(buf.obs_time, cur.flushed_obs, O);
    b.vec(buf.obs, cur.flushed_obs, O);
    // Written at the length the last state names: a record left by an interrupted checkpoint
    // is overwritten.
    OutFile f(data, OutFile::kKeep);
    f.write_at(b.bytes().data(), b.bytes().size(), cur.data_len);
    f.sync();
    f.close();
    cur.data_hash.update(b.bytes().data(), b.bytes().size());
    cur.data_len += b.bytes().size();
    cur.flushed_snaps = S;
    cur.flushed_obs = O;
  }
  // 2. The state file, replaced atomically.
  ByteWriter b;
  b.pod<std::uint64_t>(N);
  b.pod<std::uint64_t>(w.b.n);
  b.pod<std::uint64_t>(S);
  b.pod<std::uint64_t>(O);
  b.pod<std::int64_t>(w.step);
  const Disks& d = w.d;
  for (const auto* v : {&d.x, &d.y, &d.vx, &d.vy, &d.w, &d.ux, &d.uy, &d.uw, &d.fx, &d.fy, &d.tq}) b.vec(*v);
  for (const Ring* r : {&w.inner, &w.outer}) {
    b.pod(r->radius);
    b.pod(r->radial_speed);
    b.pod(r->angle);
    b.pod(r->omega);
  }
  for (const auto* v : {&w.b.x, &w.b.y, &w.b.vx, &w.b.vy, &w.b.w}) b.vec(*v);
  const NeighborTable& t = w.table;
  for (const auto* v : {&t.start, &t.nbr, &t.bstart, &t.bnbr, &t.win, &t.wout, &t.pass_i, &t.pass_j, &t.pass_k}) b.vec(*v);
  for (const auto* v : {&t.hist, &t.bhist, &t.win_hist, &t.wout_hist, &t.pass_hist}) b.vec(*v);
  const NeighborSearch::Bookkeeping k = w.search.bookkeeping();
  for (double x : {k.disk_disp, k.near_disp, k.in_angle, k.in_radius, k.out_angle, k.out_radius}) b.pod(x);
  b.pod<std::int64_t>(k.builds);
  b.pod<std::int64_t>(k.compactions);
  b.vec(integrator_state);
  b.vec(buf.initial_pos);
  b.vec(buf.compressed_pos);

  Header h{};
  std::memcpy(h.magic, kMagic, sizeof kMagic);
  h.version = kVersion;
  h.byte_order = kByteOrder;
  h.payload_bytes = b.bytes().size();
  h.data_len = cur.data_len;
  std::memcpy(h.config_sha, config_hash.data(), 32);
  const Sha256::Digest ps = Sha256::of(b.bytes().data(), b.bytes().size());
  std::memcpy(h.payload_sha, ps.data(), 32);
  const Sha256::Digest ds = cur.data_hash.peek();
  std::memcpy(h.data_sha, ds.data(), 32);
  std::strncpy(h.revision, revision.c_str(), kRevisionBytes - 1);
  const Sha256::Digest hs = Sha256::of(&h, kHashed);
  std::memcpy(h.header_sha, hs.data(), 32);
  try {
    OutFile f(tmp, OutFile::kTruncate);
    f.write(&h, sizeof h);
    f.write(b.bytes().data(), b.bytes().size());
    f.sync();
    f.close();
    rename_durable(tmp, state);
  } catch (...) {
    remove_quietly(tmp);
    throw;
  }
}

namespace {

// The header checks of a state file held in memory, in the order of the contract. Returns
// the header; throws DamagedFile, or ConfigError for another run's checkpoint (when shape).
Header check_header(const std::string& name, const std::string& state, const CheckpointShape* shape, bool check_digests) {
  ByteReader r(name, state.data(), state.size());
  if (state.size() < sizeof(Header))
    r.fail("truncated: " + std::to_string(state.size()) + " bytes, shorter than the " + std::to_string(sizeof(Header)) +
           "-byte checkpoint header");
  Header h;
  std::memcpy(&h, state.data(), sizeof h);
  if (std::memcmp(h.magic, kMagic, sizeof kMagic) != 0) r.fail("not a shearcell checkpoint (no magic)");
  if (h.byte_order != kByteOrder) r.fail("written on a machine of another byte order");
  if (h.version != kVersion)
    r.fail("checkpoint format " + std::to_string(h.version) + ", this kernel reads format " + std::to_string(kVersion));
  if (check_digests && Sha256::of(&h, kHashed) != digest_of(h.header_sha)) r.fail("header checksum mismatch (damaged)");
  if (h.revision[kRevisionBytes - 1] != '\0') r.fail("header: revision not terminated");
  if (shape) {
    if (revision_text(h.revision) != shape->revision)
      throw ConfigError("--resume: " + name + " was written by shearcell " + revision_text(h.revision) + ", this is " +
                        shape->revision + "; a resumed run must be finished by the kernel that started it (start afresh)");
    if (digest_of(h.config_sha) != shape->config_hash)
      throw ConfigError("--resume: the config differs from the one " + name + " was written with");
  }
  if (h.payload_bytes != state.size() - sizeof(Header))
    r.fail("truncated or extended: " + std::to_string(state.size() - sizeof(Header)) + " payload bytes, the header states " +
           std::to_string(h.payload_bytes));
  if (check_digests &&
      Sha256::of(state.data() + sizeof(Header), state.size() - sizeof(Header)) != digest_of(h.payload_sha))
    r.fail("checksum mismatch (damaged)");
  return h;
}

std::string check_data_digest(const std::string& data_name, const std::string& data, const Header& h, bool check_digests,
                              Sha256* running) {
  if (data.size() < h.data_len)
    return data_name + ": truncated: " + std::to_string(data.size()) + " bytes, the checkpoint names " + std::to_string(h.data_len);
  Sha256 s;
  if (check_digests || running) s.update(data.data(), static_cast<std::size_t>(h.data_len));
  if (check_digests && s.peek() != digest_of(h.data_sha))
    return data_name + ": checksum mismatch over its first " + std::to_string(h.data_len) + " bytes (damaged)";
  if (running) *running = s;
  return "";
}

}  // namespace

CheckpointImage parse_checkpoint(const std::string& state_name, const std::string& state, const std::string& data_name,
                                 const std::string& data, const CheckpointShape& sh, bool check_digests) {
  const Header h = check_header(state_name, state, &sh, check_digests);
  {
    const std::string why = check_data_digest(data_name, data, h, check_digests, nullptr);
    if (!why.empty()) throw DamagedFile(why);
  }
  ByteReader r(state_name, state.data() + sizeof(Header), state.size() - sizeof(Header));
  CheckpointImage im;
  const std::size_t N = sh.disks, B = sh.bumps;
  const auto n = r.pod<std::uint64_t>("disk count"), nb = r.pod<std::uint64_t>("bump count");
  if (n != N || nb != B)
    r.fail(std::to_string(n) + " disks and " + std::to_string(nb) + " bumps, the config makes " + std::to_string(N) + " and " +
           std::to_string(B));
  im.snaps = static_cast<std::size_t>(std::min<std::uint64_t>(r.pod<std::uint64_t>("snapshot count"), ~std::size_t(0)));
  im.obs = static_cast<std::size_t>(std::min<std::uint64_t>(r.pod<std::uint64_t>("observable count"), ~std::size_t(0)));
  if (im.snaps > sh.max_snaps || im.obs > sh.max_obs)
    r.fail(std::to_string(im.snaps) + " snapshots and " + std::to_string(im.obs) + " observables, more than the run makes");
  const auto step = r.pod<std::int64_t>("step");
  if (step < 0 || step > sh.max_step)
    r.fail("step " + std::to_string(step) + " outside the run's 0.." + std::to_string(sh.max_step));
  im.step = static_cast<long>(step);
  const long long NN = static_cast<long long>(N), NB = static_cast<long long>(B);
  for (auto* v : {&im.x, &im.y, &im.vx, &im.vy, &im.w, &im.ux, &im.uy, &im.uw, &im.fx, &im.fy, &im.tq}) *v = r.vec<double>("disk state", NN);
  for (auto& ring : im.ring)
    for (double& x : ring) x = r.pod<double>("ring state");
  for (auto* v : {&im.bx, &im.by, &im.bvx, &im.bvy, &im.bw}) *v = r.vec<double>("bump state", NB);
  NeighborTable& t = im.table;
  t.start = r.vec<std::int32_t>("table starts");
  t.nbr = r.vec<std::int32_t>("table entries");
  t.bstart = r.vec<std::int32_t>("bump table starts");
  t.bnbr = r.vec<std::int32_t>("bump table entries");
  t.win = r.vec<std::int32_t>("inner wall list");
  t.wout = r.vec<std::int32_t>("outer wall list");
  t.pass_i = r.vec<std::int32_t>("pass list i");
  t.pass_j = r.vec<std::int32_t>("pass list j", static_cast<long long>(t.pass_i.size()));
  t.pass_k = r.vec<std::int32_t>("pass list entries", hist_size(sh.history, t.pass_i.size()));
  t.hist = r.vec<double>("table history", hist_size(sh.history, t.nbr.size()));
  t.bhist = r.vec<double>("bump table history", hist_size(sh.history, t.bnbr.size()));
  t.win_hist = r.vec<double>("inner wall history", hist_size(sh.history, t.win.size()));
  t.wout_hist = r.vec<double>("outer wall history", hist_size(sh.history, t.wout.size()));
  t.pass_hist = r.vec<double>("pass list history", hist_size(sh.history, t.pass_i.size()));
  if (t.start.empty()) r.fail("table starts: empty (a checkpoint is written after the first table build)");
  check_csr(r, "table", t.start, t.nbr, N, N);
  check_csr(r, "bump table", t.bstart, t.bnbr, N, B);
  check_indices(r, "inner wall list", t.win, N);
  check_indices(r, "outer wall list", t.wout, N);
  check_indices(r, "pass list i", t.pass_i, N);
  check_indices(r, "pass list j", t.pass_j, N);
  check_indices(r, "pass list entries", t.pass_k, t.nbr.size());
  NeighborSearch::Bookkeeping& k = im.bookkeeping;
  for (double* x : {&k.disk_disp, &k.near_disp, &k.in_angle, &k.in_radius, &k.out_angle, &k.out_radius}) *x = r.pod<double>("bookkeeping");
  k.builds = static_cast<long>(r.pod<std::int64_t>("bookkeeping"));
  k.compactions = static_cast<long>(r.pod<std::int64_t>("bookkeeping"));
  im.integrator = r.vec<double>("integrator state", static_cast<long long>(sh.integrator_state));
  im.out.initial_pos = r.vec<double>("initial positions", 2 * NN);
  im.out.compressed_pos = r.vec<double>("compressed positions");
  if (!im.out.compressed_pos.empty() && im.out.compressed_pos.size() != 2 * N)
    r.fail("compressed positions: " + std::to_string(im.out.compressed_pos.size()) + " values, expected 0 or " + std::to_string(2 * N));
  if (r.left() != 0) r.fail(std::to_string(r.left()) + " bytes after the last field");

  // The data file, up to the length the state names.
  ByteReader g(data_name, data.data(), static_cast<std::size_t>(h.data_len));
  OutputBuffers& o = im.out;
  o.n = N;
  std::size_t snaps = 0, obs = 0;
  while (g.left() > 0) {
    if (g.pod<std::uint32_t>("record magic") != kRecordMagic) g.fail("record " + std::to_string(snaps) + ": bad magic");
    const auto s = g.pod<std::uint64_t>("record snapshot count"), ob = g.pod<std::uint64_t>("record observable count");
    if (s > im.snaps - snaps || ob > im.obs - obs) g.fail("records hold more snapshots or observables than the state names");
    const long long S = static_cast<long long>(s), O = static_cast<long long>(ob);
    append(o.snap_step, g.vec<std::int64_t>("snapshot steps", S));
    append(o.snap_time, g.vec<double>("snapshot times", S));
    append(o.pos, g.vec<double>("positions", 2 * NN * S));
    append(o.vel, g.vec<double>("velocities", 2 * NN * S));
    append(o.spin, g.vec<double>("spins", NN * S));
    const std::vector<std::int64_t> off = g.vec<std::int64_t>("contact offsets", sh.contacts ? S : 0);
    get_contacts(g, o.contacts, N);
    for (std::int64_t x : off) {
      if (x < o.contact_offset.back() || x > static_cast<std::int64_t>(o.contacts.size()))
        g.fail("contact offsets out of order or beyond the contacts");
      o.contact_offset.push_back(x);
    }
    if (static_cast<std::size_t>(o.contact_offset.back()) != o.contacts.size())
      g.fail(sh.contacts ? "contact offsets do not end at the last contact" : "contact rows in a run without contacts");
    append(o.obs_step, g.vec<std::int64_t>("observable steps", O));
    append(o.obs_time, g.vec<double>("observable times", O));
    append(o.obs, g.vec<ObservableRow>("observables", O));
    snaps += static_cast<std::size_t>(s);
    obs += static_cast<std::size_t>(ob);
  }
  if (snaps != im.snaps || obs != im.obs)
    g.fail("holds " + std::to_string(snaps) + " snapshots and " + std::to_string(obs) + " observables, the state names " +
           std::to_string(im.snaps) + " and " + std::to_string(im.obs));
  im.data_len = h.data_len;
  return im;
}

std::vector<double> read_checkpoint(const std::string& out, const CheckpointShape& shape, World& w, OutputBuffers& buf,
                                    CheckpointCursor& cur) {
  const std::string state = state_path(out), data = data_path(out);
  std::string sbytes, dbytes, why;
  struct stat st;
  if (::stat(state.c_str(), &st) != 0)
    throw ConfigError("--resume: no checkpoint " + state + " (" + os_reason(errno) + "; was the run started with -o " + out + "?)");
  if (!read_file(state, sbytes, why, std::uint64_t(1) << 32)) throw DamagedFile(state + ": cannot read: " + why);
  // The data length comes from a header whose own checksum is checked first; the data file
  // is read only up to that length, and only if it is at least that long.
  const Header h = check_header(state, sbytes, &shape, true);
  if (::stat(data.c_str(), &st) != 0) throw DamagedFile(data + ": " + os_reason(errno));
  if (static_cast<std::uint64_t>(st.st_size) < h.data_len)
    throw DamagedFile(data + ": truncated: " + std::to_string(st.st_size) + " bytes, the checkpoint names " + std::to_string(h.data_len));
  if (!read_file(data, dbytes, why, static_cast<std::uint64_t>(st.st_size) + (1 << 20)))
    throw DamagedFile(data + ": cannot read: " + why);
  CheckpointImage im = parse_checkpoint(state, sbytes, data, dbytes, shape, true);
  std::vector<double> integrator = apply_checkpoint(std::move(im), w, buf, cur);
  cur.data_hash.reset();
  cur.data_hash.update(dbytes.data(), static_cast<std::size_t>(cur.data_len));
  // Drop a record written after the state (a checkpoint interrupted between its two writes).
  if (dbytes.size() > cur.data_len) truncate_file(data, cur.data_len);
  return integrator;
}

std::vector<double> apply_checkpoint(CheckpointImage&& im, World& w, OutputBuffers& buf, CheckpointCursor& cur) {
  // Every check passed: apply.
  w.step = im.step;
  w.t = static_cast<double>(w.step) * w.dt;
  Disks& d = w.d;
  d.x = std::move(im.x);
  d.y = std::move(im.y);
  d.vx = std::move(im.vx);
  d.vy = std::move(im.vy);
  d.w = std::move(im.w);
  d.ux = std::move(im.ux);
  d.uy = std::move(im.uy);
  d.uw = std::move(im.uw);
  d.fx = std::move(im.fx);
  d.fy = std::move(im.fy);
  d.tq = std::move(im.tq);
  Ring* rings[] = {&w.inner, &w.outer};
  for (int k = 0; k < 2; ++k) {
    rings[k]->radius = im.ring[k][0];
    rings[k]->radial_speed = im.ring[k][1];
    rings[k]->angle = im.ring[k][2];
    rings[k]->omega = im.ring[k][3];
  }
  w.b.x = std::move(im.bx);
  w.b.y = std::move(im.by);
  w.b.vx = std::move(im.bvx);
  w.b.vy = std::move(im.bvy);
  w.b.w = std::move(im.bw);
  // Into the reserved capacity of the table, so the time loop still does not allocate.
  NeighborTable& t = w.table;
  auto put = [](auto& to, const auto& from) { to.assign(from.begin(), from.end()); };
  put(t.start, im.table.start);
  put(t.nbr, im.table.nbr);
  put(t.bstart, im.table.bstart);
  put(t.bnbr, im.table.bnbr);
  put(t.win, im.table.win);
  put(t.wout, im.table.wout);
  put(t.pass_i, im.table.pass_i);
  put(t.pass_j, im.table.pass_j);
  put(t.pass_k, im.table.pass_k);
  put(t.hist, im.table.hist);
  put(t.bhist, im.table.bhist);
  put(t.win_hist, im.table.win_hist);
  put(t.wout_hist, im.table.wout_hist);
  put(t.pass_hist, im.table.pass_hist);
  t.derive_rows();
  w.search.restore(im.bookkeeping);
  OutputBuffers& o = im.out;
  append(buf.snap_step, o.snap_step);
  append(buf.snap_time, o.snap_time);
  append(buf.pos, o.pos);
  append(buf.vel, o.vel);
  append(buf.spin, o.spin);
  buf.contact_offset.insert(buf.contact_offset.end(), o.contact_offset.begin() + 1, o.contact_offset.end());
  append(buf.contacts, o.contacts);
  append(buf.obs_step, o.obs_step);
  append(buf.obs_time, o.obs_time);
  append(buf.obs, o.obs);
  buf.initial_pos = std::move(o.initial_pos);
  buf.compressed_pos = std::move(o.compressed_pos);
  cur.flushed_snaps = buf.snap_step.size();
  cur.flushed_obs = buf.obs.size();
  cur.data_len = im.data_len;
  return std::move(im.integrator);
}


std::string check_checkpoint_digests(const std::string& state) {
  std::string sbytes, dbytes, why;
  if (!read_file(state, sbytes, why, std::uint64_t(1) << 32)) return "cannot read: " + why;
  try {
    const Header h = check_header(state, sbytes, nullptr, true);
    const std::string data = state + ".data";
    struct stat st;
    if (::stat(data.c_str(), &st) != 0) return "its data file " + data + ": " + os_reason(errno);
    if (static_cast<std::uint64_t>(st.st_size) < h.data_len)
      return "its data file " + data + " is truncated: " + std::to_string(st.st_size) + " bytes, the checkpoint names " +
             std::to_string(h.data_len);
    if (!read_file(data, dbytes, why, static_cast<std::uint64_t>(st.st_size) + (1 << 20))) return data + ": cannot read: " + why;
    const std::string bad = check_data_digest(data, dbytes, h, true, nullptr);
    if (!bad.empty()) return bad;
  } catch (const DamagedFile& e) {
    const std::string m = e.what();
    return m.compare(0, state.size() + 2, state + ": ") == 0 ? m.substr(state.size() + 2) : m;
  }
  return "";
}

bool looks_like_checkpoint(const std::string& path) {
  if (!regular_file_problem(path).empty()) return false;
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return false;
  char m[sizeof kMagic];
  const bool ok = std::fread(m, 1, sizeof m, f) == sizeof m && std::memcmp(m, kMagic, sizeof m) == 0;
  std::fclose(f);
  return ok;
}

void remove_checkpoint(const std::string& out) {
  remove_quietly(state_path(out));
  remove_quietly(data_path(out));
  remove_quietly(out + ".ckpt.tmp");
}

}  // namespace shearcell
