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
    // One length for a cube (as before the lengths were per axis), else L_x, L_y, L_z.
    if (pack.cube()) h5.write(g + "/box_side", {pack.box[0]}, "m");
    else h5.write(g + "/box_side", {pack.box[0], pack.box[1], pack.box[2]}, "m");
    h5.write_attribute(g + "/box_side", "boundary", boundary_name(pack.boundary));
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
        if (L.size() != 1 && L.size() != 3) bad("box_side is not 1 (a cube) or 3 lengths");
        for (double l : L)
          if (!(l > 0.) || !std::isfinite(l)) bad("box_side missing or not > 0");
        pack.box = L.size() == 1 ? Eigen::Vector3d::Constant(L[0]) : Eigen::Vector3d(L[0], L[1], L[2]);
        // Files without the attribute predate periodic cells: walls.
        const std::string boundary =
          h5.has_attribute(g + "/box_side", "boundary") ? h5.read_attribute(g + "/box_side", "boundary") : "walls";
        if (boundary != "walls" && boundary != "periodic") bad("unknown boundary '" + boundary + "'");
        pack.boundary = boundary == "periodic" ? Boundary::periodic : Boundary::walls;
        for (std::size_t k = 0; k < n; ++k)
          {
            const double r = pack.radius[k];
            if (!(r > 0.) || !std::isfinite(r)) bad("radius " + std::to_string(k) + " is not > 0");
            pack.position.emplace_back(x[3 * k], x[3 * k + 1], x[3 * k + 2]);
            // A periodic centre may have left [0, L) through a face, but not by a cell side.
            for (int c = 0; c < 3; ++c)
              if (const double lo = pack.periodic() ? -pack.box[c] : -r, hi = pack.box[c] - lo;
                  !(x[3 * k + c] > lo && x[3 * k + c] < hi))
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
            const long long j_end = n + (pack.periodic() ? 0 : n_walls);
            if (i[k] < 0 || i[k] >= (long long)n || j[k] <= i[k] || j[k] >= j_end)
              bad("contact " + std::to_string(k) + " has invalid sphere indices (or a wall in a periodic cell)");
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

  Eigen::Vector3d wrapped_position(const SpherePack &pack, unsigned int i)
  {
    Eigen::Vector3d x = pack.position[i];
    if (pack.periodic())
      for (int c = 0; c < 3; ++c) x[c] -= pack.box[c] * std::floor(x[c] / pack.box[c]);
    return x;
  }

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
    // Periodic: the centres wrapped into the cell, then the images of the spheres that cross
    // a face (one per combination of crossed faces), flagged image = 1.
    std::vector<Eigen::Vector3d> x;
    std::vector<unsigned int> sphere;
    std::vector<double> image;
    for (unsigned int i = 0; i < n; ++i)
      {
        x.push_back(wrapped_position(pack, i));
        sphere.push_back(i);
        image.push_back(0.);
      }
    if (pack.periodic())
      for (unsigned int i = 0; i < n; ++i)
        {
          const Eigen::Vector3d xi = x[i];
          Eigen::Vector3d shift = Eigen::Vector3d::Zero();  // per axis: the image's move, or 0
          for (int c = 0; c < 3; ++c)
            shift[c] =
              xi[c] < pack.radius[i] ? pack.box[c] : (xi[c] > pack.box[c] - pack.radius[i] ? -pack.box[c] : 0.);
          for (int mask = 1; mask < 8; ++mask)
            {
              bool crosses = true;
              Eigen::Vector3d y = xi;
              for (int c = 0; c < 3; ++c)
                if (mask & (1 << c))
                  {
                    crosses = crosses && shift[c] != 0.;
                    y[c] += shift[c];
                  }
              if (!crosses) continue;
              x.push_back(y);
              sphere.push_back(i);
              image.push_back(1.);
            }
        }
    std::vector<double> radius, coord, fsum, unbalanced, index;
    for (unsigned int i : sphere)
      {
        radius.push_back(pack.radius[i]);
        coord.push_back(coordination[i]);
        fsum.push_back(force_sum[i]);
        unbalanced.push_back(net[i].norm());
        index.push_back(i);
      }
    std::ostringstream s;
    s.precision(12);
    s << "<PointData Scalars=\"radius\">\n";
    data_array(s, "radius", radius);
    data_array(s, "coordination", coord);
    data_array(s, "force_sum", fsum);
    data_array(s, "unbalanced_force", unbalanced);
    if (pack.periodic())
      {
        data_array(s, "sphere", index);
        data_array(s, "image", image);
      }
    s << "</PointData>\n";
    points(s, x);
    cells(s, "Verts", x.size(), 1);
    atomic_write_text(path, polydata(x.size(), 0, s.str()));
  }

  void write_vtp_cell(const std::string &path, const SpherePack &pack)
  {
    // The twelve edges of the box, two points each.
    std::vector<Eigen::Vector3d> ends;
    const Eigen::Vector3d &L = pack.box;
    for (int axis = 0; axis < 3; ++axis)
      for (int corner = 0; corner < 4; ++corner)
        {
          Eigen::Vector3d a = Eigen::Vector3d::Zero();
          a[(axis + 1) % 3] = corner & 1 ? L[(axis + 1) % 3] : 0.;
          a[(axis + 2) % 3] = corner & 2 ? L[(axis + 2) % 3] : 0.;
          Eigen::Vector3d b = a;
          b[axis] = L[axis];
          ends.push_back(a);
          ends.push_back(b);
        }
    std::ostringstream s;
    s.precision(12);
    points(s, ends);
    cells(s, "Lines", 12, 2);
    atomic_write_text(path, polydata(ends.size(), 12, s.str()));
  }

  void write_vtp_contacts(const std::string &path, const SpherePack &pack, const std::vector<ContactForce> &contacts)
  {
    std::vector<Eigen::Vector3d> ends;
    std::vector<double> N, a, a0, wall;
    for (const ContactForce &c : contacts)
      {
        const Eigen::Vector3d xi = wrapped_position(pack, c.i);  // a crossing line leaves the cell
        ends.push_back(xi);
        ends.push_back(c.j < pack.size() && !pack.periodic() ? pack.position[c.j]
                                                             : Eigen::Vector3d(xi + c.distance * c.normal));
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
