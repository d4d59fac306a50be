#include "dem/bed_file.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>

namespace tillage::dem {

namespace {

constexpr char kMagic[8] = {'T', 'S', 'B', 'E', 'D', '\0', '\0', '\1'};

uint64_t fnv1a(const void* data, size_t n, uint64_t h = 1469598103934665603ull) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; ++i) {
    h ^= p[i];
    h *= 1099511628211ull;
  }
  return h;
}

class Writer {
 public:
  template <class T>
  void put(const T& v) {
    buf_.append(reinterpret_cast<const char*>(&v), sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put<uint64_t>(v.size());
    buf_.append(reinterpret_cast<const char*>(v.data()), v.size() * sizeof(T));
  }
  std::string& bytes() { return buf_; }

 private:
  std::string buf_;
};

class Reader {
 public:
  Reader(const std::string& data, const std::string& path) : data_(data), path_(path) {}
  template <class T>
  T get() {
    need(sizeof(T));
    T v;
    std::memcpy(&v, data_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {  // length as stored
    const uint64_t n = get<uint64_t>();
    need(n * sizeof(T));
    v.resize(n);
    // Plain-old-data element types (Eigen fixed vectors, quaternions, Bond) as written by put_vector.
    std::memcpy(static_cast<void*>(v.data()), data_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
  }
  template <class T>
  void get_vector(std::vector<T>& v, uint64_t expected) {
    get_vector(v);
    if (v.size() != expected)
      throw ConfigError("bed file " + path_ + ": inconsistent array length " + std::to_string(v.size()) +
                        ", header says " + std::to_string(expected));
  }

 private:
  void need(size_t n) const {
    if (pos_ + n > data_.size()) throw ConfigError("bed file " + path_ + " is truncated (" + std::to_string(data_.size()) + " bytes)");
  }
  const std::string& data_;
  std::string path_;
  size_t pos_ = 0;
};

}  // namespace

uint64_t material_hash(const MaterialTable& t) {
  uint64_t h = fnv1a("materials", 9);
  for (int a = 0; a < t.size(); ++a) {
    const Material& m = t.material(a);
    h = fnv1a(m.name.data(), m.name.size(), h);
    const double v[3] = {m.density, m.shear_modulus, m.poisson};
    h = fnv1a(v, sizeof v, h);
  }
  for (int a = 0; a < t.size(); ++a)
    for (int b = 0; b < t.size(); ++b) {
      if (!t.has_pair(a, b)) continue;
      const PairParameters& p = t.pair_parameters(a, b);
      const double v[4] = {p.restitution, p.friction, p.rolling_friction, p.surface_energy};
      h = fnv1a(v, sizeof v, h);
    }
  return h;
}

std::string encode_bed(const Simulation& sim) {
  const Particles& p = sim.particles();
  const Clumps& c = sim.clumps();
  Writer w;
  w.bytes().append(kMagic, 8);
  w.put<uint32_t>(kBedFormatVersion);
  w.put<uint64_t>(p.size());
  w.put<uint64_t>(c.size());
  w.put<uint64_t>(material_hash(sim.materials()));
  w.put_vector(p.x);
  w.put_vector(p.v);
  w.put_vector(p.omega);
  w.put_vector(p.radius);
  w.put_vector(p.mass);
  w.put_vector(p.inv_mass);
  w.put_vector(p.inv_inertia);
  w.put_vector(p.clump);
  w.put_vector(p.material);
  w.put_vector(p.layer);
  w.put_vector(p.x0);
  w.put_vector(p.id);
  w.put_vector(c.x);
  w.put_vector(c.v);
  w.put_vector(c.angular_momentum);
  w.put_vector(c.omega);
  w.put_vector(c.q);
  w.put_vector(c.mass);
  w.put_vector(c.inertia);
  w.put_vector(c.member_start);
  w.put_vector(c.members);
  w.put_vector(c.member_offset);
  const BondEngine* bonds = sim.bonds();
  w.put_vector(bonds ? bonds->bonds() : std::vector<Bond>{});
  const uint64_t sum = fnv1a(w.bytes().data(), w.bytes().size());
  w.put<uint64_t>(sum);
  return std::move(w.bytes());
}

void save_bed(const Simulation& sim, const std::string& path) {
  const std::string bytes = encode_bed(sim);
  const std::string tmp = path + ".partial";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw ConfigError("cannot write bed file " + tmp);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    if (!out) throw ConfigError("write failed: " + tmp);
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) throw ConfigError("cannot rename " + tmp + " to " + path);
}

void load_bed(Simulation& sim, const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError("cannot open bed file " + path);
  const std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  decode_bed(sim, data, path);
}

void decode_bed(Simulation& sim, const std::string& data, const std::string& path) {
  if (data.size() < 8 + 4 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw ConfigError("bed file " + path + " is not a tillage_sim bed (bad magic)");
  Reader r(data, path);
  for (int k = 0; k < 8; ++k) r.get<char>();
  const uint32_t version = r.get<uint32_t>();
  if (version != kBedFormatVersion)
    throw ConfigError("bed file " + path + " has format version " + std::to_string(version) + "; this build reads version " +
                      std::to_string(kBedFormatVersion) + " (prepare the bed again)");
  if (data.size() < 8 + 8) throw ConfigError("bed file " + path + " is truncated");
  uint64_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (fnv1a(data.data(), data.size() - 8) != stored)
    throw ConfigError("bed file " + path + " is corrupted or truncated (checksum mismatch)");
  const uint64_t n = r.get<uint64_t>(), nc = r.get<uint64_t>(), mhash = r.get<uint64_t>();
  if (mhash != material_hash(sim.materials()))
    throw ConfigError("bed file " + path + " was prepared with other materials or interaction parameters (hash " +
                      std::to_string(mhash) + ", scene " + std::to_string(material_hash(sim.materials())) + ")");
  Particles p;
  r.get_vector(p.x, n);
  r.get_vector(p.v, n);
  r.get_vector(p.omega, n);
  r.get_vector(p.radius, n);
  r.get_vector(p.mass, n);
  r.get_vector(p.inv_mass, n);
  r.get_vector(p.inv_inertia, n);
  r.get_vector(p.clump, n);
  r.get_vector(p.material, n);
  r.get_vector(p.layer, n);
  r.get_vector(p.x0, n);
  r.get_vector(p.id, n);
  p.force.assign(n, Vec3::Zero());
  p.torque.assign(n, Vec3::Zero());
  Clumps c;
  r.get_vector(c.x, nc);
  r.get_vector(c.v, nc);
  r.get_vector(c.angular_momentum, nc);
  r.get_vector(c.omega, nc);
  r.get_vector(c.q, nc);
  r.get_vector(c.mass, nc);
  r.get_vector(c.inertia, nc);
  const uint64_t starts = nc > 0 ? nc + 1 : 0;
  r.get_vector(c.member_start, starts);
  const uint64_t members = starts ? c.member_start.back() : 0;
  r.get_vector(c.members, members);
  r.get_vector(c.member_offset, members);
  std::vector<Bond> bonds;
  r.get_vector(bonds);  // the bond count is not in the header
  for (int m : p.material)
    if (m >= sim.materials().size()) throw ConfigError("bed file " + path + ": material index out of range");
  if (!bonds.empty() && !sim.bonds())
    throw ConfigError("bed file " + path + " holds " + std::to_string(bonds.size()) +
                      " bonds but the scene has no bond model (add a bonds: section)");
  sim.particles() = std::move(p);
  sim.clumps() = std::move(c);
  if (sim.bonds()) sim.bonds()->replace_bonds(std::move(bonds));
  sim.initialize();
}

}  // namespace tillage::dem
