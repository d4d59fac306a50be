#include "dem/bed_file.h"

#include <cmath>
#include <cstring>

#include "dem/atomic_file.h"
#include "dem/binary_io.h"

namespace tillage::dem {

namespace {

constexpr char kMagic[8] = {'T', 'S', 'B', 'E', 'D', '\0', '\0', '\1'};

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
      for (const auto& [key, value] : p.differing_from_defaults()) {
        h = fnv1a(key.data(), key.size(), h);
        h = fnv1a(&value, sizeof value, h);
      }
    }
  return h;
}

void put_bonds(ByteWriter& w, const std::vector<Bond>& bonds) {
  w.put<uint64_t>(bonds.size());
  for (const Bond& b : bonds) {
    w.put(b.i);
    w.put(b.j);
    w.put(b.disc_radius);
    w.put(b.normal_force);
    w.put(b.shear_force);
    w.put(b.twist_moment);
    w.put(b.bend_moment);
  }
}

std::vector<Bond> get_bonds(ByteReader& r) {
  const uint64_t n = r.get<uint64_t>();
  constexpr size_t kBondBytes = 2 * sizeof(uint32_t) + 3 * sizeof(double) + 2 * sizeof(Vec3);
  if (n > r.remaining() / kBondBytes) throw ConfigError(r.what() + " is truncated or corrupted: " + std::to_string(n) + " bonds");
  std::vector<Bond> bonds(n);
  for (Bond& b : bonds) {
    b.i = r.get<uint32_t>();
    b.j = r.get<uint32_t>();
    b.disc_radius = r.get<double>();
    b.normal_force = r.get<double>();
    b.shear_force = r.get<Vec3>();
    b.twist_moment = r.get<double>();
    b.bend_moment = r.get<Vec3>();
  }
  return bonds;
}

void put_particles(ByteWriter& w, const Particles& p, bool with_step_fields) {
  p.for_each_field([&](const ParticleField& f, const auto& a) {
    if (f.in_bed || with_step_fields) w.put_vector(a);
  });
}

void get_particles(ByteReader& r, Particles& p, uint64_t n, bool with_step_fields) {
  p.for_each_field([&](const ParticleField& f, auto& a) {
    if (!f.in_bed && !with_step_fields) {
      a.assign(n, zero_value<typename std::decay_t<decltype(a)>::value_type>());
      return;
    }
    r.get_vector(a);
    if (a.size() != n && !(f.optional && a.empty()))
      throw ConfigError(r.what() + ": inconsistent length of particle array " + f.name + ": " + std::to_string(a.size()) +
                        " entries for " + std::to_string(n) + " particles");
  });
}

void put_clumps(ByteWriter& w, const Clumps& c) {
  c.for_each_field([&](const ClumpField&, const auto& a) { w.put_vector(a); });
}

void get_clumps(ByteReader& r, Clumps& c, uint64_t nc) {
  c.for_each_field([&](const ClumpField& f, auto& a) {
    uint64_t expected = nc;
    if (f.length == ClumpFieldLength::starts) expected = nc > 0 ? nc + 1 : 0;
    if (f.length == ClumpFieldLength::per_member) expected = c.member_start.empty() ? 0 : c.member_start.back();
    r.get_vector(a, expected, std::string("clump array ") + f.name);
  });
}

void check_particle_state(const Particles& p, const Clumps& c, const std::vector<Bond>& bonds, const MaterialTable& materials,
                          const std::string& what) {
  const size_t n = p.size(), nc = c.size();
  const auto bad = [&](const std::string& why) { throw ConfigError(what + " is corrupted: " + why); };
  for (size_t i = 0; i < n; ++i) {
    if (p.material[i] >= materials.size()) bad("material index " + std::to_string(p.material[i]) + " out of range");
    if (p.clump[i] < -1 || p.clump[i] >= static_cast<int64_t>(nc)) bad("clump index out of range");
    // Beyond a kilometre a position is not a bed's (and the neighbour grid's extent would overflow).
    if (!(p.radius[i] > 0.0 && p.radius[i] < 1e3) || !(p.mass[i] > 0.0) || !std::isfinite(p.mass[i]) ||
        !(p.x[i].cwiseAbs().maxCoeff() < 1e3) || !p.v[i].allFinite() || !p.omega[i].allFinite())
      bad("particle " + std::to_string(i) + " has a radius or mass out of range, or a position, velocity or spin not finite or beyond 1 km");
  }
  for (size_t k = 0; k < nc; ++k) {
    // A clump's rigid-body state moves its members at the first step: it must be a body's.
    const bool body = c.x[k].cwiseAbs().maxCoeff() < 1e3 && c.v[k].allFinite() && c.angular_momentum[k].allFinite() &&
                      c.omega[k].allFinite() && c.q[k].coeffs().allFinite() && std::abs(c.q[k].norm() - 1.0) < 1e-6 &&
                      c.mass[k] > 0.0 && std::isfinite(c.mass[k]) && (c.inertia[k].array() > 0.0).all() && c.inertia[k].allFinite();
    if (!body)
      bad("clump " + std::to_string(k) + " has a position beyond 1 km, a non-unit orientation, a non-positive mass or inertia, "
          "or a velocity or spin not finite");
  }
  for (const Vec3& o : c.member_offset)
    if (!(o.cwiseAbs().maxCoeff() < 1e3)) bad("a clump member's offset is not finite or beyond 1 km");
  if (nc > 0) {
    if (c.member_start.front() != 0) bad("clump member list does not start at 0");
    for (size_t k = 0; k < nc; ++k)
      if (c.member_start[k + 1] < c.member_start[k]) bad("clump member list goes backwards");
    for (uint32_t m : c.members)
      if (m >= n) bad("clump member index out of range");
  }
  for (const Bond& b : bonds)
    if (b.i >= n || b.j >= n || b.i == b.j) bad("bond between particles " + std::to_string(b.i) + " and " + std::to_string(b.j));
}

std::string encode_bed(const Simulation& sim) {
  const Particles& p = sim.particles();
  const Clumps& c = sim.clumps();
  ByteWriter w;
  w.put_bytes(kMagic, 8);
  w.put<uint32_t>(kBedFormatVersion);
  w.put<uint64_t>(p.size());
  w.put<uint64_t>(c.size());
  w.put<uint64_t>(material_hash(sim.materials()));
  put_particles(w, p, false);
  put_clumps(w, c);
  const BondEngine* bonds = sim.bonds();
  put_bonds(w, bonds ? bonds->bonds() : std::vector<Bond>{});
  const uint64_t sum = fnv1a(w.bytes().data(), w.bytes().size());
  w.put<uint64_t>(sum);
  return std::move(w.bytes());
}

void save_bed(const Simulation& sim, const std::string& path) { write_file_atomically(path, encode_bed(sim)); }

void load_bed(Simulation& sim, const std::string& path) { decode_bed(sim, read_file_bytes(path, "bed file"), path); }

void decode_bed(Simulation& sim, const std::string& data, const std::string& path) {
  const std::string what = "bed file " + path;
  if (data.size() < 8 + 4 || std::memcmp(data.data(), kMagic, 8) != 0)
    throw ConfigError(what + " is not a tillage_sim bed (bad magic)");
  ByteReader r(data.data(), data.size(), what);
  for (int k = 0; k < 8; ++k) r.get<char>();
  const uint32_t version = r.get<uint32_t>();
  if (version != kBedFormatVersion)
    throw ConfigError(what + " has format version " + std::to_string(version) + "; this build reads version " +
                      std::to_string(kBedFormatVersion) + " (prepare the bed again)");
  if (data.size() < 8 + 4 + 8) throw ConfigError(what + " is truncated");
  uint64_t stored = 0;
  std::memcpy(&stored, data.data() + data.size() - 8, 8);
  if (fnv1a(data.data(), data.size() - 8) != stored) throw ConfigError(what + " is corrupted or truncated (checksum mismatch)");
  ByteReader body(data.data(), data.size() - 8, what);
  for (int k = 0; k < 12; ++k) body.get<char>();
  const uint64_t n = body.get<uint64_t>(), nc = body.get<uint64_t>(), mhash = body.get<uint64_t>();
  if (mhash != material_hash(sim.materials()))
    throw ConfigError(what + " was prepared with other materials or interaction parameters (hash " + std::to_string(mhash) +
                      ", scene " + std::to_string(material_hash(sim.materials())) + ")");
  Particles p;
  get_particles(body, p, n, false);
  Clumps c;
  get_clumps(body, c, nc);
  std::vector<Bond> bonds = get_bonds(body);  // the bond count is not in the header
  if (body.remaining() != 0) throw ConfigError(what + " is corrupted: " + std::to_string(body.remaining()) + " bytes left over");
  check_particle_state(p, c, bonds, sim.materials(), what);
  if (!bonds.empty() && !sim.bonds())
    throw ConfigError(what + " holds " + std::to_string(bonds.size()) + " bonds but the scene has no bond model (add a bonds: section)");
  sim.particles() = std::move(p);
  sim.clumps() = std::move(c);
  if (sim.bonds()) sim.bonds()->replace_bonds(std::move(bonds));
  try {
    sim.initialize();  // the time-step check reads the grains' sizes and masses from the file
  } catch (const ConfigError& e) {
    throw ConfigError(what + " cannot be run: " + e.what());
  } catch (const StabilityError& e) {  // nothing has run yet: the file's state is at fault
    throw ConfigError(what + " cannot be run: " + e.what());
  }
}

}  // namespace tillage::dem
