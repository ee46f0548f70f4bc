// A mass-spring body relaxed to static equilibrium in Bullet's deformable
// world (BulletSoftBody 3.24: btDeformableMassSpringForce on a btSoftBody).
// Nodes may be held at given positions (the probe's contact and the anchors);
// the rest settle where the springs' forces balance. Only the equilibrium is
// sought, so the masses are not the tissue's: each node gets the mass that
// keeps Bullet's explicit step stable (dynamic relaxation with mass scaling:
// Day 1965, Underwood 1983), and a share of every velocity is taken away after
// each step (viscous damping). Units are SI: metres,
// newtons, joules. Bullet stays behind this header.
#pragma once

#include <array>
#include <memory>
#include <vector>

#include <mirsplan/geometry.h>

namespace mirsplan {

struct SpringNetwork {
  std::vector<Vec3> nodes;                  // rest positions, m
  std::vector<std::array<int, 2>> springs;  // node pairs, each once
  double stiffness = 1.0;                   // every spring's constant, N/m
};

struct RelaxOptions {
  double tolerance = 1e-9;  // N: done once no free node feels a net force above it
  int max_steps = 100000;
  double damping = 0.1;  // the share of every velocity taken away after each step
};

struct RelaxReport {
  int steps = 0;
  double residual = 0;  // N, the largest net force on a free node at the end
  bool converged = false;
};

class MassSpringBody {
 public:
  explicit MassSpringBody(const SpringNetwork& network);
  ~MassSpringBody();
  MassSpringBody(const MassSpringBody&) = delete;
  MassSpringBody& operator=(const MassSpringBody&) = delete;

  // Holds a node at `position` until released; a held node does not move.
  void hold(int node, const Vec3& position);
  void release(int node);
  bool held(int node) const;

  // Steps from the current positions (a warm start), from rest, until the
  // free nodes are in equilibrium.
  RelaxReport relax(const RelaxOptions& options);

  int node_count() const;
  Vec3 position(int node) const;
  // The springs' net force on a node, N: at equilibrium zero on a free node,
  // the reaction that holds it on a held one.
  Vec3 spring_force(int node) const;
  double elastic_energy() const;  // J
  double max_strain() const;      // the largest |l - l0| / l0 over the springs

 private:
  struct World;
  std::unique_ptr<World> world_;
  std::vector<std::array<int, 2>> springs_;
  std::vector<double> rest_lengths_;
  // The springs at node i, by index: node_springs_[node_spring_offsets_[i] ..
  // node_spring_offsets_[i + 1]), so a node's force reads only its own.
  std::vector<int> node_spring_offsets_, node_springs_;
  std::vector<double> inverse_masses_;
  double stiffness_;
  double residual() const;
  double length(std::size_t spring) const;  // current, m
};

}  // namespace mirsplan
