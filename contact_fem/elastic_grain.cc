#include "elastic_grain.h"

#include "surface_profile.h"

#include "../common/input_error.h"

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>
#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/data_postprocessor.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

namespace pscreep
{
  namespace contact_fem
  {
    using namespace dealii;

    namespace
    {
      enum BoundaryId : types::boundary_id
      {
        lower_surface = 0,
        axis = 1,
        mid_plane = 2
      };
      enum ManifoldId : types::manifold_id
      {
        sphere_id = 0,
        interior_id = 1
      };

      double lame_lambda(double E, double nu) { return E * nu / ((1. + nu) * (1. - 2. * nu)); }
      double lame_mu(double E, double nu) { return E / (2. * (1. + nu)); }

      /// The axisymmetric small strain (e_rr, e_zz, e_tt, e_rz) of a vector field with value
      /// v = (u_r, u_z) and gradient G at radius r.
      struct AxisymmetricStrain
      {
        double rr, zz, tt, rz;
        AxisymmetricStrain(const Tensor<1, 2> &v, const Tensor<2, 2> &G, double r)
            : rr(G[0][0]), zz(G[1][1]), tt(v[0] / r), rz(0.5 * (G[0][1] + G[1][0]))
        {
        }
        double trace() const { return rr + zz + tt; }
        double dot(const AxisymmetricStrain &o) const { return rr * o.rr + zz * o.zz + tt * o.tt + 2. * rz * o.rz; }
      };

      /// Stresses for the VTU output: sigma_rr, sigma_zz, sigma_tt, sigma_rz, von Mises (Pa).
      class StressPostprocessor : public DataPostprocessor<2>
      {
      public:
        StressPostprocessor(double lambda_, double mu_) : lambda(lambda_), mu(mu_) {}
        void evaluate_vector_field(const DataPostprocessorInputs::Vector<2> &in,
                                   std::vector<Vector<double>> &out) const override
        {
          for (unsigned int q = 0; q < in.solution_values.size(); ++q)
            {
              const double r = std::max(in.evaluation_points[q][0], 1e-12 * (1. + in.evaluation_points[q].norm()));
              Tensor<1, 2> v;
              Tensor<2, 2> G;
              for (unsigned int c = 0; c < 2; ++c)
                {
                  v[c] = in.solution_values[q][c];
                  G[c] = in.solution_gradients[q][c];
                }
              // On the axis u_r/r -> du_r/dr.
              const AxisymmetricStrain e(v, G, r);
              const double tt = in.evaluation_points[q][0] < 1e-12 ? e.rr : e.tt;
              const double tr = e.rr + e.zz + tt;
              const double s_rr = lambda * tr + 2. * mu * e.rr, s_zz = lambda * tr + 2. * mu * e.zz,
                           s_tt = lambda * tr + 2. * mu * tt, s_rz = 2. * mu * e.rz;
              out[q](0) = s_rr;
              out[q](1) = s_zz;
              out[q](2) = s_tt;
              out[q](3) = s_rz;
              out[q](4) = std::sqrt(
                0.5 * ((s_rr - s_zz) * (s_rr - s_zz) + (s_zz - s_tt) * (s_zz - s_tt) + (s_tt - s_rr) * (s_tt - s_rr)) +
                3. * s_rz * s_rz);
            }
        }
        std::vector<std::string> get_names() const override
        {
          return {"sigma_rr", "sigma_zz", "sigma_tt", "sigma_rz", "von_mises"};
        }
        std::vector<DataComponentInterpretation::DataComponentInterpretation>
        get_data_component_interpretation() const override
        {
          return std::vector<DataComponentInterpretation::DataComponentInterpretation>(
            5, DataComponentInterpretation::component_is_scalar);
        }
        UpdateFlags get_needed_update_flags() const override
        {
          return update_values | update_gradients | update_quadrature_points;
        }

      private:
        const double lambda, mu;
      };
    }  // namespace

    void MeshRefinement::validate(double R) const
    {
      if (!(zone_radius > 0. && zone_radius < R))
        throw_out_of_range("Mesh/zone radius (candidate contact zone)", zone_radius,
                           "in (0, R) with R = " + std::to_string(R) + " m");
      if (!(surface_element_size > 1e-7 * R && surface_element_size <= zone_radius / 4.))
        throw_out_of_range("Mesh/surface element size", surface_element_size,
                           "in (1e-7 R, zone radius / 4] (at least 4 elements across the zone)");
      if (!(grading > 0.05 && grading <= 2.)) throw_out_of_range("Mesh/Grading", grading, "in (0.05, 2]");
      if (global_refinements > 6) throw_out_of_range("Mesh/Global refinements", global_refinements, "<= 6");
    }

    ElasticGrain::ElasticGrain(double R, double E, double nu, const MeshRefinement &m)
        : radius(R), youngs_modulus(E), poisson_ratio(nu), mesh(m), sphere_manifold(Point<2>(0., R)), fe(FE_Q<2>(1), 2),
          mapping(1)
    {
      require_positive("Contact geometry/Grain radius", R, "m");
      mesh.validate(R);
    }

    double sphere_cap_height(double R, double r) { return r * r / (R + std::sqrt(std::max(0., R * R - r * r))); }

    unsigned int ElasticGrain::n_cells() const { return triangulation.n_active_cells(); }
    unsigned int ElasticGrain::n_dofs() const { return dof_handler.n_dofs(); }

    void ElasticGrain::make_grid()
    {
      // Quarter disc x, y >= 0, turned by -90 degrees about the origin and lifted by R:
      // (x, y) -> (y, R - x) is a rotation, so the cells keep their orientation.
      GridGenerator::quarter_hyper_ball(triangulation, Point<2>(), radius);
      triangulation.reset_all_manifolds();
      GridTools::transform([this](const Point<2> &p) { return Point<2>(p[1], radius - p[0]); }, triangulation);
      triangulation.set_all_manifold_ids(interior_id);
      const double tol = 1e-10 * radius;
      for (const auto &cell : triangulation.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const Point<2> c = cell->face(f)->center();
              if (std::abs(c[0]) < tol)
                {
                  cell->face(f)->set_boundary_id(axis);
                  cell->face(f)->set_manifold_id(numbers::flat_manifold_id);
                }
              else if (std::abs(c[1] - radius) < tol)
                {
                  cell->face(f)->set_boundary_id(mid_plane);
                  cell->face(f)->set_manifold_id(numbers::flat_manifold_id);
                }
              else
                {
                  cell->face(f)->set_boundary_id(lower_surface);
                  cell->face(f)->set_manifold_id(sphere_id);
                }
            }
      triangulation.set_manifold(sphere_id, sphere_manifold);
      interior_manifold.initialize(triangulation);
      triangulation.set_manifold(interior_id, interior_manifold);
      triangulation.refine_global(mesh.global_refinements);

      // Geometric grading toward the arc of the lower surface with r <= zone_radius.
      const double phi_zone = std::asin(mesh.zone_radius / radius);
      const Point<2> centre(0., radius);
      const Point<2> zone_end(mesh.zone_radius, sphere_height(mesh.zone_radius));
      auto distance_to_zone = [&](const Point<2> &p) {
        const Tensor<1, 2> d = p - centre;
        const double phi = std::atan2(d[0], -d[1]);  // angle from the downward axis
        if (phi <= phi_zone) return std::abs(radius - d.norm());
        return p.distance(zone_end);
      };
      for (unsigned int cycle = 0;; ++cycle)
        {
          unsigned int flagged = 0;
          for (const auto &cell : triangulation.active_cell_iterators())
            {
              const double h = cell->diameter() / std::sqrt(2.);
              if (h > mesh.surface_element_size + mesh.grading * distance_to_zone(cell->center()))
                {
                  cell->set_refine_flag();
                  ++flagged;
                }
            }
          if (flagged == 0) break;
          if (cycle >= mesh.max_refinement_cycles || triangulation.n_active_cells() > 2000000)
            throw InputError("Mesh: surface element size " + std::to_string(mesh.surface_element_size) +
                             " m needs more than " + std::to_string(mesh.max_refinement_cycles) +
                             " refinement cycles or 2e6 cells; increase the element size or the grading");
          triangulation.execute_coarsening_and_refinement();
        }
    }

    void ElasticGrain::setup_system()
    {
      dof_handler.reinit(triangulation);
      dof_handler.distribute_dofs(fe);
      constraints.clear();
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      const FEValuesExtractors::Scalar u_r(0), u_z(1);
      VectorTools::interpolate_boundary_values(mapping, dof_handler, axis, Functions::ZeroFunction<2>(2), constraints,
                                               fe.component_mask(u_r));
      VectorTools::interpolate_boundary_values(mapping, dof_handler, mid_plane, Functions::ZeroFunction<2>(2),
                                               constraints, fe.component_mask(u_z));
      constraints.close();

      DynamicSparsityPattern dsp(dof_handler.n_dofs());
      DoFTools::make_sparsity_pattern(dof_handler, dsp, constraints, false);
      sparsity_pattern.copy_from(dsp);
      stiffness_matrix.reinit(sparsity_pattern);

      // Candidate contact nodes: u_z of the free vertices of the lower surface in the zone.
      std::map<types::global_dof_index, double> dof_radius;
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == lower_surface)
            for (unsigned int v = 0; v < 2; ++v)
              {
                const double r = cell->face(f)->vertex(v)[0];
                const types::global_dof_index dof = cell->face(f)->vertex_dof_index(v, 1);
                if (r <= mesh.zone_radius * (1. + 1e-10) && !constraints.is_constrained(dof)) dof_radius[dof] = r;
              }
      std::vector<std::pair<double, types::global_dof_index>> nodes;
      for (const auto &[dof, r] : dof_radius) nodes.emplace_back(r, dof);
      std::sort(nodes.begin(), nodes.end());
      candidate_dof.clear();
      candidate_radius.clear();
      for (const auto &[r, dof] : nodes)
        {
          candidate_radius.push_back(r);
          candidate_dof.push_back(dof);
        }
    }

    void ElasticGrain::assemble_system()
    {
      const double lambda = lame_lambda(youngs_modulus, poisson_ratio), mu = lame_mu(youngs_modulus, poisson_ratio);
      const QGauss<2> quadrature(2);
      FEValues<2> fe_values(current_mapping(), fe, quadrature,
                            update_values | update_gradients | update_quadrature_points | update_JxW_values);
      const unsigned int n = fe.n_dofs_per_cell();
      FullMatrix<double> cell_matrix(n, n);
      std::vector<types::global_dof_index> local_dofs(n);
      const FEValuesExtractors::Vector u(0);
      std::vector<AxisymmetricStrain> strain;

      for (const auto &cell : dof_handler.active_cell_iterators())
        {
          fe_values.reinit(cell);
          cell_matrix = 0;
          for (const unsigned int q : fe_values.quadrature_point_indices())
            {
              const double r = fe_values.quadrature_point(q)[0];
              const double w = 2. * numbers::PI * r * fe_values.JxW(q);
              strain.clear();
              for (unsigned int i = 0; i < n; ++i)
                strain.emplace_back(fe_values[u].value(i, q), fe_values[u].gradient(i, q), r);
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j <= i; ++j)
                  cell_matrix(i, j) +=
                    (lambda * strain[i].trace() * strain[j].trace() + 2. * mu * strain[i].dot(strain[j])) * w;
            }
          for (unsigned int i = 0; i < n; ++i)
            for (unsigned int j = i + 1; j < n; ++j) cell_matrix(i, j) = cell_matrix(j, i);
          cell->get_dof_indices(local_dofs);
          constraints.distribute_local_to_global(cell_matrix, local_dofs, stiffness_matrix);
        }

      // Lumped projected area of each surface node: integral of phi_i 2 pi r |n_z| ds.
      Vector<double> area(dof_handler.n_dofs());
      const QGauss<1> face_quadrature(3);
      FEFaceValues<2> fe_face(current_mapping(), fe, face_quadrature,
                              update_values | update_quadrature_points | update_normal_vectors | update_JxW_values);
      Vector<double> cell_area(n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary() && cell->face(f)->boundary_id() == lower_surface)
            {
              fe_face.reinit(cell, f);
              cell_area = 0;
              for (const unsigned int q : fe_face.quadrature_point_indices())
                for (unsigned int i = 0; i < n; ++i)
                  if (fe.system_to_component_index(i).first == 1)
                    cell_area(i) += fe_face.shape_value(i, q) * 2. * numbers::PI * fe_face.quadrature_point(q)[0] *
                                    std::abs(fe_face.normal_vector(q)[1]) * fe_face.JxW(q);
              cell->get_dof_indices(local_dofs);
              constraints.distribute_local_to_global(cell_area, local_dofs, area);
            }
      candidate_area.resize(candidate_dof.size());
      for (unsigned int i = 0; i < candidate_dof.size(); ++i) candidate_area[i] = area(candidate_dof[i]);
    }

    void ElasticGrain::factorize() { stiffness_factorization.initialize(stiffness_matrix); }

    const Mapping<2> &ElasticGrain::current_mapping() const
    {
      if (dissolved_mapping) return *dissolved_mapping;
      return mapping;
    }

    void ElasticGrain::follow_dissolved_surface(const std::vector<double> &dissolved)
    {
      AssertDimension(dissolved.size(), candidate_radius.size());
      // u_z-shift of every vertex: the dissolved thickness at its radius, fading with its depth
      // above the undeformed surface (the cells near the contact, a/50 tall, then move whole).
      std::vector<Point<2>> support(dof_handler.n_dofs());
      DoFTools::map_dofs_to_support_points(mapping, dof_handler, support);
      const IndexSet uz = DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(1)));
      const double fade_depth = mesh.zone_radius;
      surface_shift.reinit(dof_handler.n_dofs());
      for (const auto i : uz)
        {
          const double r = support[i][0], depth = support[i][1] - sphere_height(r);
          if (r > candidate_radius.back() || depth >= fade_depth) continue;
          const double fade = (1. - std::max(0., depth) / fade_depth);
          surface_shift(i) = interpolate(candidate_radius, dissolved, r) * fade * fade;
        }
      constraints.distribute(surface_shift);  // hanging vertices stay on their parents' edges
      dissolved_mapping = std::make_unique<MappingQEulerian<2>>(1, dof_handler, surface_shift);
      build_surface_compliance();
    }

    void ElasticGrain::compute_surface_compliance()
    {
      // One back-substitution per candidate node with the one factorisation.
      const unsigned int m = candidate_dof.size();
      compliance.resize(m, m);
      Vector<double> x(dof_handler.n_dofs());
      for (unsigned int j = 0; j < m; ++j)
        {
          x = 0;
          x(candidate_dof[j]) = 1.;
          stiffness_factorization.solve(x);
          for (unsigned int i = 0; i < m; ++i) compliance(i, j) = x(candidate_dof[i]);
        }
      compliance = 0.5 * (compliance + compliance.transpose()).eval();  // Maxwell-Betti
    }

    void ElasticGrain::run()
    {
      Timer timer;
      make_grid();
      setup_system();
      if (candidate_dof.size() < 8)
        throw InputError("Mesh: only " + std::to_string(candidate_dof.size()) +
                         " surface nodes in the contact zone; reduce the surface element size");
      setup_seconds += timer.wall_time();
      build_surface_compliance();
    }

    void ElasticGrain::build_surface_compliance()
    {
      Timer timer;
      stiffness_matrix = 0;
      assemble_system();
      setup_seconds += timer.wall_time();
      timer.restart();
      factorize();
      factorization_seconds += timer.wall_time();
      timer.restart();
      compute_surface_compliance();
      compliance_seconds += timer.wall_time();
    }

    void ElasticGrain::displacement_field(const std::vector<double> &nodal_force, double approach,
                                          Vector<double> &u) const
    {
      AssertDimension(nodal_force.size(), candidate_dof.size());
      u.reinit(dof_handler.n_dofs());
      for (unsigned int i = 0; i < candidate_dof.size(); ++i) u(candidate_dof[i]) = nodal_force[i];
      const_cast<SparseDirectUMFPACK &>(stiffness_factorization).solve(u);
      constraints.distribute(u);
      const IndexSet uz = DoFTools::extract_dofs(dof_handler, fe.component_mask(FEValuesExtractors::Scalar(1)));
      for (const auto i : uz) u(i) -= approach;
    }

    void ElasticGrain::output_results(const std::vector<double> &nodal_force, double approach,
                                      const std::string &vtu_file) const
    {
      Vector<double> u;
      displacement_field(nodal_force, approach, u);
      const StressPostprocessor stress(lame_lambda(youngs_modulus, poisson_ratio),
                                       lame_mu(youngs_modulus, poisson_ratio));
      DataOut<2> data_out;
      data_out.attach_dof_handler(dof_handler);
      const std::vector<std::string> names(2, "displacement");
      const std::vector<DataComponentInterpretation::DataComponentInterpretation> kind(
        2, DataComponentInterpretation::component_is_part_of_vector);
      data_out.add_data_vector(u, names, DataOut<2>::type_dof_data, kind);
      data_out.add_data_vector(u, stress);
      data_out.build_patches(current_mapping());
      const std::string tmp = vtu_file + ".tmp";
      {
        std::ofstream out(tmp);
        if (!out) throw InputError("cannot write '" + vtu_file + "'");
        data_out.write_vtu(out);
      }
      std::rename(tmp.c_str(), vtu_file.c_str());
    }
  }  // namespace contact_fem
}  // namespace pscreep
