#include "pack_io.h"

#include "../common/hdf5_checksum.h"
#include "../common/input_error.h"
#include "../common/run_directory.h"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pscreep::aggregate_dem
{
  void write_pack(HDF5File &h5, const std::string &g, const SpherePack &pack, const ContactMemoryMap &memory)
  {
    h5.write(g + "/radius", pack.radius, "m");
    std::vector<double> x;
    for (const auto &p : pack.position) x.insert(x.end(), {p[0], p[1], p[2]});
    h5.write_matrix(g + "/position", x, pack.size(), 3, "m");
    h5.write(g + "/box_side", {pack.box_side}, "m");
    std::vector<long long> i, j;
    std::vector<double> a0, h0, du;
    for (const auto &e : memory.entries())
      {
        i.push_back(ContactMemoryMap::first(e.first));
        j.push_back(ContactMemoryMap::second(e.first));
        a0.push_back(e.second.a0_reference);
        h0.push_back(e.second.h0_reference);
        du.push_back(e.second.dissolved);
      }
    h5.write_integers(g + "/memory/i", i);
    h5.write_integers(g + "/memory/j", j);
    h5.write(g + "/memory/a0_reference", a0, "m");
    h5.write(g + "/memory/h0_reference", h0, "m");
    h5.write(g + "/memory/dissolved", du, "m");
    h5.write_attribute(g + "/memory", "description",
                       "contact memory: j >= n is wall j - n (0: x=0, 1: x=L, 2: y=0, 3: y=L, 4: z=0, 5: z=L)");
  }

  void write_contacts(HDF5File &h5, const std::string &g, const std::vector<ContactForce> &contacts)
  {
    std::vector<long long> i, j;
    std::vector<double> a0, a, N;
    for (const ContactForce &c : contacts)
      {
        i.push_back(c.i);
        j.push_back(c.j);
        a0.push_back(c.a0);
        a.push_back(c.state.radius);
        N.push_back(c.state.force);
      }
    h5.write_integers(g + "/contacts/i", i);
    h5.write_integers(g + "/contacts/j", j);
    h5.write(g + "/contacts/a0", a0, "m");
    h5.write(g + "/contacts/a", a, "m");
    h5.write(g + "/contacts/N", N, "N");
  }

  void read_pack(const HDF5File &h5, const std::string &g, const std::string &what, SpherePack &pack,
                 ContactMemoryMap &memory)
  {
    auto bad = [&](const std::string &why) { throw InputError(what + " is corrupt or incompatible: " + why); };
    try
      {
        pack = SpherePack();
        pack.radius = h5.read(g + "/radius");
        std::size_t rows, cols;
        const std::vector<double> x = h5.read_matrix(g + "/position", rows, cols);
        const std::vector<double> L = h5.read(g + "/box_side");
        const std::size_t n = pack.radius.size();
        if (n == 0) bad("no spheres");
        if (rows != n || cols != 3) bad("position is not an n x 3 array for n = " + std::to_string(n) + " radii");
        if (L.size() != 1 || !(L[0] > 0.) || !std::isfinite(L[0])) bad("box_side missing or not > 0");
        pack.box_side = L[0];
        for (std::size_t k = 0; k < n; ++k)
          {
            const double r = pack.radius[k];
            if (!(r > 0.) || !std::isfinite(r)) bad("radius " + std::to_string(k) + " is not > 0");
            pack.position.emplace_back(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
            for (int c = 0; c < 3; ++c)
              if (!(x[3 * k + c] > -r && x[3 * k + c] < pack.box_side + r))
                bad("sphere " + std::to_string(k) + " lies outside the box");
          }
        const auto i = h5.read_integers(g + "/memory/i"), j = h5.read_integers(g + "/memory/j");
        const auto a0 = h5.read(g + "/memory/a0_reference"), h0 = h5.read(g + "/memory/h0_reference");
        const auto du = h5.read(g + "/memory/dissolved");
        const std::size_t m = i.size();
        if (j.size() != m || a0.size() != m || h0.size() != m || du.size() != m)
          bad("the contact memory arrays differ in length");
        memory = ContactMemoryMap(n, memory.flat_geometry());  // keeps the flat geometry
        for (std::size_t k = 0; k < m; ++k)
          {
            if (i[k] < 0 || i[k] >= (long long)n || j[k] <= i[k] || j[k] >= (long long)(n + n_walls))
              bad("contact " + std::to_string(k) + " has invalid sphere indices");
            const double r = pack.radius[i[k]];
            if (!(a0[k] >= 0. && a0[k] < r) || !(h0[k] > 0.) || !(du[k] >= 0.) || !std::isfinite(h0[k]) ||
                !std::isfinite(du[k]))
              bad("contact " + std::to_string(k) + " has a non-physical flat radius, distance or dissolution");
            memory.remember(pack, i[k], j[k], a0[k], h0[k]);
          }
        memory.set_dissolved(pack, du);
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        bad(e.what());
      }
  }

  void read_prepared_pack(const std::string &path, SpherePack &pack, ContactMemoryMap &memory)
  {
    const std::string what = "prepared pack file '" + path + "'";
    std::string format;
    verify_hdf5_content_checksum(path, what);
    try
      {
        const HDF5File h5(path, HDF5File::Mode::read_only);
        format = h5.read_attribute("/", "format");
        if (format != prepared_pack_format())
          throw InputError(what + " is incompatible: format '" + format + "', expected '" + prepared_pack_format() +
                           "'");
        read_pack(h5, "/pack", what, pack, memory);
      }
    catch (const InputError &)
      {
        throw;
      }
    catch (const std::exception &e)
      {
        throw InputError(what + " cannot be read (missing, corrupt or not a prepared pack): " + e.what());
      }
  }

  namespace
  {
    template <class T>
    void data_array(std::ostringstream &s, const std::string &name, const std::vector<T> &v, int components = 1)
    {
      s << "<DataArray type=\"Float64\" Name=\"" << name << "\" NumberOfComponents=\"" << components
        << "\" format=\"ascii\">\n";
      for (const T &x : v) s << x << " ";
      s << "\n</DataArray>\n";
    }

    std::string polydata(std::size_t n_points, std::size_t n_lines, const std::string &body)
    {
      std::ostringstream s;
      s << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
        << "<PolyData>\n<Piece NumberOfPoints=\"" << n_points << "\" NumberOfVerts=\"" << (n_lines ? 0 : n_points)
        << "\" NumberOfLines=\"" << n_lines << "\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << body << "</Piece>\n</PolyData>\n</VTKFile>\n";
      return s.str();
    }

    void points(std::ostringstream &s, const std::vector<Eigen::Vector3d> &x)
    {
      s << "<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n";
      for (const auto &p : x) s << p[0] << " " << p[1] << " " << p[2] << "\n";
      s << "</DataArray>\n</Points>\n";
    }

    void cells(std::ostringstream &s, const std::string &kind, std::size_t count, int per_cell)
    {
      s << "<" << kind << ">\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n";
      for (std::size_t k = 0; k < count * per_cell; ++k) s << k << " ";
      s << "\n</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n";
      for (std::size_t k = 1; k <= count; ++k) s << k * per_cell << " ";
      s << "\n</DataArray>\n</" << kind << ">\n";
    }
  }  // namespace

  void write_vtp_spheres(const std::string &path, const SpherePack &pack, const std::vector<ContactForce> &contacts)
  {
    const std::size_t n = pack.size();
    std::vector<double> coordination(n, 0.), force_sum(n, 0.);
    std::vector<Eigen::Vector3d> net(n, Eigen::Vector3d::Zero());
    for (const ContactForce &c : contacts)
      {
        coordination[c.i] += 1.;
        force_sum[c.i] += c.state.force;
        net[c.i] -= c.state.force * c.normal;
        if (c.j < n)
          {
            coordination[c.j] += 1.;
            force_sum[c.j] += c.state.force;
            net[c.j] += c.state.force * c.normal;
          }
      }
    std::vector<double> unbalanced;
    for (const auto &f : net) unbalanced.push_back(f.norm());
    std::ostringstream s;
    s.precision(12);
    s << "<PointData Scalars=\"radius\">\n";
    data_array(s, "radius", pack.radius);
    data_array(s, "coordination", coordination);
    data_array(s, "force_sum", force_sum);
    data_array(s, "unbalanced_force", unbalanced);
    s << "</PointData>\n";
    points(s, pack.position);
    cells(s, "Verts", n, 1);
    atomic_write_text(path, polydata(n, 0, s.str()));
  }

  void write_vtp_contacts(const std::string &path, const SpherePack &pack, const std::vector<ContactForce> &contacts)
  {
    std::vector<Eigen::Vector3d> ends;
    std::vector<double> N, a, a0, wall;
    for (const ContactForce &c : contacts)
      {
        const Eigen::Vector3d &xi = pack.position[c.i];
        ends.push_back(xi);
        ends.push_back(c.j < pack.size() ? pack.position[c.j] : Eigen::Vector3d(xi + c.distance * c.normal));
        N.push_back(c.state.force);
        a.push_back(c.state.radius);
        a0.push_back(c.a0);
        wall.push_back(c.j >= pack.size());
      }
    std::ostringstream s;
    s.precision(12);
    s << "<CellData Scalars=\"N\">\n";
    data_array(s, "N", N);
    data_array(s, "a", a);
    data_array(s, "a0", a0);
    data_array(s, "grain_wall", wall);
    s << "</CellData>\n";
    points(s, ends);
    cells(s, "Lines", contacts.size(), 2);
    atomic_write_text(path, polydata(ends.size(), contacts.size(), s.str()));
  }
}  // namespace pscreep::aggregate_dem
