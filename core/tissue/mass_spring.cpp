#include "tissue/mass_spring.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <BulletCollision/BroadphaseCollision/btDbvtBroadphase.h>
#include <BulletSoftBody/btDeformableBodySolver.h>
#include <BulletSoftBody/btDeformableMassSpringForce.h>
#include <BulletSoftBody/btDeformableMultiBodyConstraintSolver.h>
#include <BulletSoftBody/btDeformableMultiBodyDynamicsWorld.h>
#include <BulletSoftBody/btSoftBody.h>
#include <BulletSoftBody/btSoftBodyRigidBodyCollisionConfiguration.h>

namespace mirsplan {
namespace {

// Any step will do for a static answer: with it the masses are chosen (1 s,
// so each node's mass is its springs' total stiffness, in kg).
constexpr double kTimeStep = 1.0;

btVector3 bt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
Vec3 vec(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

}  // namespace

// One world a body: the body is alone in it, without gravity or collisions
// (the probe's contact is a held set of nodes, decided outside).
struct MassSpringBody::World {
  btSoftBodyRigidBodyCollisionConfiguration configuration;
  btCollisionDispatcher dispatcher{&configuration};
  btDbvtBroadphase broadphase;
  btDeformableBodySolver body_solver;
  btDeformableMultiBodyConstraintSolver constraint_solver;
  std::unique_ptr<btDeformableMultiBodyDynamicsWorld> world;
  std::unique_ptr<btSoftBody> body;
  std::unique_ptr<btDeformableMassSpringForce> springs;

  World() {
    constraint_solver.setDeformableSolver(&body_solver);
    world = std::make_unique<btDeformableMultiBodyDynamicsWorld>(
        &dispatcher, &broadphase, &constraint_solver, &configuration, &body_solver);
    world->setGravity(btVector3(0, 0, 0));
    world->getWorldInfo().m_gravity.setZero();
  }
  ~World() {
    if (body) world->removeSoftBody(body.get());
  }
};

MassSpringBody::MassSpringBody(const SpringNetwork& network)
    : world_(std::make_unique<World>()), springs_(network.springs), stiffness_(network.stiffness) {
  const int n = static_cast<int>(network.nodes.size());
  if (n == 0 || !(stiffness_ > 0))
    throw std::invalid_argument("a mass-spring body needs nodes and k > 0");
  // The explicit step is stable while dt^2 k_i / m_i < 2 for every node's
  // summed stiffness k_i (Gershgorin); m_i = dt^2 k_i keeps a factor 2 spare.
  std::vector<btScalar> m(n, 0.0);
  for (const auto& s : springs_) m[s[0]] += stiffness_, m[s[1]] += stiffness_;
  std::vector<btVector3> x(n);
  for (int i = 0; i < n; ++i)
    x[i] = bt(network.nodes[i]), m[i] = kTimeStep * kTimeStep * std::max(m[i], stiffness_);
  world_->body =
      std::make_unique<btSoftBody>(&world_->world->getWorldInfo(), n, x.data(), m.data());
  btSoftBody& body = *world_->body;
  body.m_cfg.collisions = 0;
  body.m_sleepingThreshold = 0;  // a body at rest must still be stepped
  body.setActivationState(DISABLE_DEACTIVATION);
  for (const auto& s : springs_) {
    body.appendLink(s[0], s[1]);
    rest_lengths_.push_back((network.nodes[s[0]] - network.nodes[s[1]]).norm());
  }
  // Bullet resets every rest length to the current length on the first step
  // after links are added; done now, at rest, it keeps the rest state.
  body.updateConstants();
  body.m_bUpdateRtCst = false;
  for (int i = 0; i < n; ++i) inverse_masses_.push_back(body.m_nodes[i].m_im);
  node_spring_offsets_.assign(n + 1, 0);
  for (const auto& s : springs_) ++node_spring_offsets_[s[0] + 1], ++node_spring_offsets_[s[1] + 1];
  for (int i = 0; i < n; ++i) node_spring_offsets_[i + 1] += node_spring_offsets_[i];
  node_springs_.resize(node_spring_offsets_[n]);
  std::vector<int> next(node_spring_offsets_.begin(), node_spring_offsets_.end() - 1);
  for (std::size_t k = 0; k < springs_.size(); ++k)
    for (int end : springs_[k]) node_springs_[next[end]++] = static_cast<int>(k);
  world_->world->addSoftBody(&body);
  world_->springs = std::make_unique<btDeformableMassSpringForce>(stiffness_, 0.0, true);
  world_->world->addForce(&body, world_->springs.get());
}

MassSpringBody::~MassSpringBody() = default;

int MassSpringBody::node_count() const { return static_cast<int>(world_->body->m_nodes.size()); }

void MassSpringBody::hold(int node, const Vec3& position) {
  btSoftBody::Node& n = world_->body->m_nodes[node];
  n.m_x = n.m_q = bt(position);
  n.m_v.setZero();
  n.m_im = 0;
}

void MassSpringBody::release(int node) { world_->body->m_nodes[node].m_im = inverse_masses_[node]; }

bool MassSpringBody::held(int node) const { return world_->body->m_nodes[node].m_im == 0; }

Vec3 MassSpringBody::position(int node) const { return vec(world_->body->m_nodes[node].m_x); }

RelaxReport MassSpringBody::relax(const RelaxOptions& options) {
  RelaxReport report;
  btSoftBody& body = *world_->body;
  const int n = body.m_nodes.size();
  for (int i = 0; i < n; ++i) body.m_nodes[i].m_v.setZero();
  while ((report.residual = residual()) > options.tolerance && report.steps < options.max_steps) {
    for (int k = 0; k < 10; ++k, ++report.steps) {
      world_->world->stepSimulation(kTimeStep, 1, kTimeStep);
      for (int i = 0; i < n; ++i) body.m_nodes[i].m_v *= 1.0 - options.damping;
    }
  }
  report.converged = report.residual <= options.tolerance;
  return report;
}

double MassSpringBody::residual() const {
  std::vector<Vec3> f(node_count(), Vec3::Zero());
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const Vec3 d = position(springs_[k][1]) - position(springs_[k][0]);
    const double length = d.norm();
    if (length == 0) continue;
    const Vec3 pull = stiffness_ * (length - rest_lengths_[k]) * d / length;
    f[springs_[k][0]] += pull, f[springs_[k][1]] -= pull;
  }
  double worst = 0;
  for (int i = 0; i < node_count(); ++i)
    if (!held(i)) worst = std::max(worst, f[i].norm());
  return worst;
}
double MassSpringBody::length(std::size_t spring) const {
  return (position(springs_[spring][0]) - position(springs_[spring][1])).norm();
}

Vec3 MassSpringBody::spring_force(int node) const {
  Vec3 f = Vec3::Zero();
  for (int i = node_spring_offsets_[node]; i < node_spring_offsets_[node + 1]; ++i) {
    const int k = node_springs_[i];
    const auto& s = springs_[k];
    const int other = s[0] == node ? s[1] : s[0];
    const Vec3 d = position(other) - position(node);
    const double length = d.norm();
    if (length > 0) f += stiffness_ * (length - rest_lengths_[k]) * d / length;
  }
  return f;
}

double MassSpringBody::elastic_energy() const {
  double e = 0;
  for (std::size_t k = 0; k < springs_.size(); ++k) {
    const double stretch = length(k) - rest_lengths_[k];
    e += 0.5 * stiffness_ * stretch * stretch;
  }
  return e;
}

double MassSpringBody::max_strain() const {
  double strain = 0;
  for (std::size_t k = 0; k < springs_.size(); ++k)
    strain = std::max(strain, std::abs(length(k) - rest_lengths_[k]) / rest_lengths_[k]);
  return strain;
}

}  // namespace mirsplan
