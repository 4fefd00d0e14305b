// Continuous-time certification of a trajectory over [0, T] (docs/collision.md).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "problem/certify_kernels.hpp"
#include "support/scratch.hpp"
#include "sextic/model/detail/arm_batch.hpp"
#include "sextic/model/segment_distance.hpp"
#include "sextic/problem/trajectory_problem.hpp"

namespace sextic {

namespace {
// A link's two ends over a block's lanes, as the vector loops read them.
certify_kernels::Ends block_ends(const ArmBatch& ab, const LinkCapsule& link) {
  return {{ab.x[link.a], ab.y[link.a], ab.z[link.a]}, {ab.x[link.b], ab.y[link.b], ab.z[link.b]}};
}

}  // namespace

// Both passes keep the same promise (no contact deeper than the tolerance falls between checked
// times) but check different times, so about a contact shallower than the tolerance they can
// disagree. The verdict is always the bulk pass's, the one fitness() uses: a result's feasibility
// and fitness are then those its solver was given (a local search pressed against an obstacle
// otherwise ends "infeasible" at a point its own objective scored feasible). The measurement keeps
// its clearances, and says so when it saw what the verdict did not.
Certification TrajectoryProblem::certify(std::span<const double> g, bool measure_clearance) const {
  return measure_clearance ? certify_measured(g, nullptr, {}) : certify_pass(g, false);
}

Certification TrajectoryProblem::certify_measured(std::span<const double> g, std::optional<Certification>* bulk,
                                                  std::span<const ArmBatch> blocks) const {
  Certification measured = certify_pass(g, true);
  // A contact deeper than the tolerance in the true distance is one the bulk pass cannot miss, so
  // its verdict is known (twice the tolerance: a margin for rounding in the bounds).
  if (checker_->measure() == ClearanceMeasure::exact && measured.min_clearance < -2.0 * measured.tolerance)
    return measured;
  std::optional<Certification> kept;
  std::optional<Certification>& pass = bulk ? *bulk : kept;
  pass = certify_pass(g, false, blocks);
  const Certification& verdict = *pass;
  if (verdict.collision_free == measured.collision_free) return measured;
  if (verdict.collision_free) {
    std::array<char, 32> depth{};
    std::snprintf(depth.data(), depth.size(), "%.3g", -measured.min_clearance);
    measured.note = "the measurement found a contact " + std::string(depth.data()) +
                    " mm deep, within the tolerance; certification cleared it";
  } else if (!verdict.first_contact_time) {
    measured.note = verdict.note;
  } else {
    // The bulk pass checked a time in contact that the measurement stepped over: fold in its depth.
    const double t = *verdict.first_contact_time;
    const double clearance = clearance_at(motion_->trajectory(g), t);
    if (clearance < measured.min_clearance) {
      measured.min_clearance = clearance;
      measured.min_clearance_time = t;
    }
    measured.first_contact_time = t;
    measured.note = "certification found a contact at a time the measurement's steps passed over";
  }
  measured.collision_free = verdict.collision_free;
  return measured;
}

Certification TrajectoryProblem::certify_pass(std::span<const double> g, bool measure_clearance,
                                              std::span<const ArmBatch> blocks) const {
  motion_->check(g);
  const std::size_t n = joints();
  const Scenario& s = scenario_;
  // The motion over [0, T] of x (T follows x with a free duration); for the sextic its polynomials
  // are SexticJoint's, to the bit. Built when first needed: a motion the bulk test clears whole
  // needs none (the trajectory's duration is duration(g), to the bit).
  std::optional<Trajectory> built;
  auto motion = [&]() -> const Trajectory& {
    if (!built) built.emplace(motion_->trajectory(g));
    return *built;
  };
  const double duration = motion_->duration(g);
  Certification c;
  c.tolerance = s.certify_tolerance;
  // Per joint, max |qd| over [0, T], for the global speed bound, and max |qdd|, for the local ones
  // (below; the sextic's only when they are needed).
  std::array<double, kMaxJoints> top_speed{}, top_acceleration{};
  bool accelerations = !sextic_;
  for (std::size_t j = 0; j < n; ++j) {
    if (sextic_) {
      top_speed[j] = sextic_->max_velocity(g, j).value;
    } else {
      const JointMaxima m = motion_->joint_maxima(g, j, false);
      top_speed[j] = m.velocity.value;
      top_acceleration[j] = m.acceleration.value;
    }
    c.speed_bound += top_speed[j] * reach_[j];
  }
  c.min_clearance = std::numeric_limits<double>::infinity();
  std::array<double, kMaxJoints> q{};
  std::array<Vec3, kMaxArmPoints> arm;
  const std::size_t points = s.robot.arm_point_count();
  const std::span<const Vec3> arm_view(arm.data(), points);
  // Steps are at least tolerance / speed, so there are at most speed * T / tolerance of them. A
  // motion needing more than this many checks (an arm sweeping kilometres, e.g. for an absurd G) is
  // reported as not certified rather than checked for minutes.
  constexpr double kMaxSteps = 2e6;
  if (!(c.speed_bound * duration / c.tolerance <= kMaxSteps)) {
    c.collision_free = false;
    c.note = "not certified: the arm moves too far for the tolerance (more than 2e6 checks)";
    return c;
  }
  auto place = [&](double t) {
    const Trajectory& path = motion();
    for (std::size_t j = 0; j < n; ++j) q[j] = path.position(j, t);
    s.robot.arm_points(std::span<const double>(q.data(), n), std::span<Vec3>(arm.data(), points));
  };
  auto pose_at = [&](double t) {  // a checked time
    place(t);
    ++c.steps;
  };

  // Local speeds over [a, b]: |qd_j(t)| <= |qd_j(a)| + A_j (t - a) and <= |qd_j(b)| + A_j (b - t),
  // so over the interval it is at most their crossing, (|qd_j(a)| + |qd_j(b)| + A_j (b - a)) / 2
  // (A_j = max |qdd_j|), and never above max |qd_j|. Each link's points then move at most
  // sum_j speed_j link_reach_[c][j] (its own distances to the joints that move it), and the gap of
  // a self-collision pair shrinks at most sum_j speed_j pair_reach_[p][j] (joints that move both
  // links turn them as one body and do not change it).
  std::array<double, kMaxJoints> local{};
  const std::size_t links = capsules_.size(), pairs = s.self_pairs.size();
  // Every link's, then every pair's (kept per thread, as the buffers below, not allocated at every
  // call).
  thread_local std::vector<double> entry_speed;
  entry_speed.assign(links + pairs, 0.0);
  const std::span<const double> link_speed = std::span<const double>(entry_speed).first(links);
  const std::span<const double> pair_speed = std::span<const double>(entry_speed).subspan(links);
  auto local_speeds = [&](double a, double b) {
    if (!accelerations) {
      for (std::size_t j = 0; j < n; ++j) top_acceleration[j] = sextic_->joint(j, g).max_abs_acceleration().value;
      accelerations = true;
    }
    const Trajectory& path = motion();
    for (std::size_t j = 0; j < n; ++j)
      local[j] = std::min(top_speed[j], 0.5 * (std::abs(path.velocity(j, a)) + std::abs(path.velocity(j, b)) +
                                               top_acceleration[j] * (b - a)));
  };
  auto any_point_speed = [&] {
    double v = 0.0;
    for (std::size_t j = 0; j < n; ++j) v += local[j] * reach_[j];
    return v;
  };
  // The speeds of every link and pair over [a, b], and the fastest of them.
  auto link_speeds = [&](double a, double b, LinkSpeeds& speeds) {
    if (a == 0.0 && b == duration)  // the whole motion: the maxima themselves
      local = top_speed;
    else
      local_speeds(a, b);
    const double fastest = entry_speeds(std::span<const double>(local.data(), n), entry_speed);
    speeds = {link_speed, pair_speed, any_point_speed()};
    return fastest;
  };

  // Conservative advancement over [from, to]: from each checked time no link can reach contact
  // within the checker's time bound for the interval's speeds (at least tolerance / the fastest
  // link or pair), so no contact deeper than the tolerance falls between two checks out of
  // contact (inside one, a report measuring on steps further and refine() covers the gaps). False
  // at a contact. `from` is checked unless it was the last time checked.
  double last_checked = -1.0, last_depth = 0.0;
  // Measuring: every checked time and its clearance, in time order, for refine(). Out of contact
  // only a clearance below the least so far can change the report, so there the pairs that cannot
  // come below it are not measured (clearance_below(), clearance() to the bit below its cutoff), and
  // the value kept is then only known to be at least that least (`exact` false): refine(), which
  // needs exact values only beside a contact, measures those it uses in full. Once a contact is
  // seen, every pose is measured in full.
  struct Measured {
    double t, clearance;
    bool exact;
  };
  thread_local std::vector<Measured> measured;
  measured.clear();
  // Measuring, a checker whose clearance decides contact to the bit needs no contact test.
  const bool clearance_decides = measure_clearance && checker_->clearance_decides_contact();
  // `judge`: whether the check may settle the verdict (refine()'s checks, out of time order, may
  // not: the first contact is the advancement's). `clear`: the pose at t (already posed) is known
  // to be out of contact.
  auto check_posed = [&](double t, bool judge, bool clear) {
    last_checked = t;
    double& depth = last_depth;
    depth = 0.0;
    bool touching = false;
    if (measure_clearance) {
      const double cutoff = c.min_clearance > 0.0 ? c.min_clearance : std::numeric_limits<double>::infinity();
      const PoseClearance pc = checker_->clearance_below(arm_view, cutoff);
      if (pc.clearance < c.min_clearance) {
        c.min_clearance = pc.clearance;
        c.min_clearance_time = t;
      }
      depth = std::max(0.0, -pc.clearance);
      measured.push_back({t, pc.clearance, pc.clearance < cutoff || cutoff == std::numeric_limits<double>::infinity()});
      touching = pc.clearance <= 0.0;
    }
    // After the first contact the verdict and its time are settled (a report measures on).
    if (judge && c.collision_free && !clear && (clearance_decides ? touching : checker_->in_collision(arm_view))) {
      c.first_contact_time = t;
      c.collision_free = false;
    }
    return depth;
  };
  auto check = [&](double t, bool judge = true) {
    pose_at(t);
    return check_posed(t, judge, false);
  };
  // Measuring, the deepest contact to within a tenth of its depth (kContactDepthStep) or the
  // tolerance: an exact distance changes no faster than the fastest link or pair moves (`fastest`;
  // the superquadric's measure is taken to, as its stepping always has), so over [a, b] between
  // two checks it stays above (c_a + c_b - fastest (b - a)) / 2. Each interval with a check in
  // contact whose bound is below the deepest so far less that margin is halved, until none is (the
  // deepest only deepens, so an interval cleared stays cleared). Between two checks out of
  // contact conservative advancement keeps every contact within the tolerance.
  auto refine = [&](double fastest) {
    if (!(c.min_clearance < 0.0) || !(fastest > 0.0)) return;
    auto margin = [&] { return std::max(c.tolerance, kContactDepthStep * -c.min_clearance); };
    thread_local std::vector<std::array<double, 4>> open;  // t_a, c_a, t_b, c_b
    open.clear();
    // (A clearance that is not a number bounds nothing: its intervals are left as checked.)
    // A value not measured in full stands for one at least a positive least, so above 0 (whatever
    // the checker returned for it): the same intervals open, and their values are measured in full.
    auto exact = [&](Measured& at) {
      if (!at.exact) {
        place(at.t);  // a time already checked: not a step
        at = {at.t, checker_->clearance(arm_view).clearance, true};
      }
      return at.clearance;
    };
    for (std::size_t i = measured.size(); i-- > 1;) {
      if (!(measured[i - 1].clearance < 0.0 || measured[i].clearance < 0.0)) continue;
      const double ca = exact(measured[i - 1]), cb = exact(measured[i]);
      if (!std::isnan(ca) && !std::isnan(cb)) open.push_back({measured[i - 1].t, ca, measured[i].t, cb});
    }
    while (!open.empty()) {
      const auto [ta, ca, tb, cb] = open.back();
      open.pop_back();
      if (0.5 * (ca + cb - fastest * (tb - ta)) >= c.min_clearance - margin()) continue;
      const double tm = 0.5 * (ta + tb);
      if (!(ta < tm && tm < tb)) continue;  // as fine as time can be split
      check(tm, false);
      const double cm = measured.back().clearance;
      if (std::isnan(cm)) continue;
      open.push_back({tm, cm, tb, cb});
      open.push_back({ta, ca, tm, cm});
    }
  };
  auto advance = [&](double from, double to) {
    LinkSpeeds speeds;
    const double fastest = link_speeds(from, to, speeds);
    double t = from;
    double depth = last_checked == from ? last_depth : check(from);
    // A positive time bound at a time stepped to proves every link and pair that moves over
    // [from, to] out of contact there, so the bound, which the next step needs anyway, spares the
    // contact test, when each entry either moves or is fixed (no joint moves it: its pose is the
    // one checked at `from`, to the bit; one whose speed bound is merely 0 may still differ in the
    // last bit, and would need the test). Not when measuring: a report steps by other rules.
    bool bound_clears = !measure_clearance && checker_->time_bound_clears_contact();
    for (std::size_t e = 0; bound_clears && e < entry_speed.size(); ++e)
      bound_clears = entry_speed[e] > 0.0 || entry_fixed_[e];
    double bound = std::numeric_limits<double>::quiet_NaN();  // the time bound at t, when known
    while (t < to) {
      if (!c.collision_free && !measure_clearance) return false;
      if (!(fastest > 0.0)) {  // nothing moves over the interval: the first pose is every pose
        t = to;
      } else if (depth > 0.0) {
        // Measuring through a contact (the time bound is 0 there): steps of its depth's travel
        // (kContactCoarseStep), which refine() then fills in where the deepest point may lie,
        // rather than stepping through a deep contact at the tolerance (thousands of steps).
        t = std::min(to, t + std::max(c.tolerance, kContactCoarseStep * depth) / fastest);
      } else {
        if (std::isnan(bound)) bound = checker_->time_lower_bound(arm_view, speeds);
        t = std::min(to, t + std::max(bound, c.tolerance / fastest));
      }
      if (bound_clears && t < to) {
        pose_at(t);
        bound = checker_->time_lower_bound(arm_view, speeds);
        depth = check_posed(t, true, bound > 0.0);
      } else {
        bound = std::numeric_limits<double>::quiet_NaN();
        depth = check(t);
      }
    }
    if (measure_clearance) refine(fastest);
    return c.collision_free;
  };

  const std::span<const double> times = sample_times();
  const std::size_t m = times.size();
  // The sample times of x's motion: the sextic's are `times` (its own are a copy), read without a
  // virtual call at every sample.
  auto time_at = [&](std::size_t k) { return sextic_ ? times[k] : motion_->sample_time(k, g); };
  // With no obstacles there are no boxes, and the links' gaps stay infinite.
  const std::span<const Aabb> boxes = checker_->contact_bounds();
  if (measure_clearance || (boxes.empty() && !s.obstacles.empty()) || c.speed_bound <= 0.0) {
    if (c.speed_bound <= 0.0) {  // the arm does not move: the first pose is every pose
      check(0.0);
      if (c.collision_free || measure_clearance) check(duration);
      return c;
    }
    // Measuring, over the whole motion at once, each link with its speed over [0, T]: a report
    // checks every time it steps to, and per-interval speeds would add a check at every sample
    // (more than they save on most motions).
    if (m < 2 || measure_clearance) {
      advance(0.0, duration);
      return c;
    }
    // Else interval by interval between the samples, each with its own speeds.
    for (std::size_t k = 1; k < m; ++k)
      if (!advance(time_at(k - 1), time_at(k)) && !measure_clearance) return c;
    return c;
  }

  // In bulk. At every time sample, G = the smallest gap between a link segment's bounding box and
  // a contact box (a lower bound on how far any link is from an obstacle), and P = the smallest
  // gap two self-collision pairs' midpoints allow (exact for two spheres, a lower bound for
  // capsules). Between samples k-1 and k no point moves faster than a speed bound V and no pair's
  // gap shrinks faster than R, so at time t a link is at least
  // max(G_(k-1) - V (t - t_(k-1)), G_k - V (t_k - t)) from an obstacle, which stays positive over
  // the whole interval when G_(k-1) + G_k > V (t_k - t_(k-1)); the same for P with R. V and R are
  // first the bounds over [0, T], then the interval's own (local_speeds()); then the same test is
  // made link by link and pair by pair, each with its own speed, with its box gap and then with its
  // exact distance. Only the intervals that fail all of these are advanced through step by step,
  // with the guarantee of the sequential check.
  constexpr double kMargin = 1e-6;  // mm: far above the rounding of the gaps and of V h
  double top_rate = 0.0;  // the fastest pair over [0, T]
  for (std::size_t p = 0; p < pairs; ++p) {
    double v = 0.0;
    for (std::size_t j = 0; j < n; ++j) v += top_speed[j] * pair_reach_[p * n + j];
    top_rate = std::max(top_rate, v);
  }
  const certify_kernels::Kernels& loops = certify_kernels::kernels();
  JointBatch qb;
  ArmBatch computed;
  const ArmBatch* block = &computed;  // the block's kinematics, computed or kept
  if (!blocks.empty() && blocks.size() != block_count(m))
    throw std::logic_error("certification was handed the kinematics of other samples");
  alignas(64) double gap[kBatchSamples], pair_gap[kBatchSamples];
  double previous_gap = 0.0, previous_pair_gap = 0.0, previous_time = 0.0;
  std::array<Vec3, kMaxArmPoints> previous_arm;  // the last sample of the block before
  auto point = [&](std::size_t index, std::size_t lane, bool earlier) {
    return earlier && lane == 0 ? previous_arm[index] : block->point(index, earlier ? lane - 1 : lane);
  };
  // Per block, link by link and lane by lane, the squared gap between the link's box and the
  // nearest contact box; pair by pair, half the midpoint bound (the loops below compute them for
  // the smallest gaps, and keep them here), and the same at the previous block's last sample.
  // (Written before they are read: no need to clear them.)
  thread_local Scratch<double> link_gap2_store, half_apart_store;
  double* const link_gap2 = link_gap2_store.take(links * kBatchSamples).data();
  double* const half_apart = half_apart_store.take(pairs * kBatchSamples).data();
  thread_local std::vector<double> previous_link_gap2, previous_half_apart;
  previous_link_gap2.assign(links, 0.0);
  previous_half_apart.assign(pairs, 0.0);
  // Lane by lane, every link's and pair's gap at the block's samples, side by side (row k + 1 for
  // lane k; row 0 the previous block's last sample), for each_clear()'s vector test: a link's the
  // root of its least squared box gap (ObstacleTree::gap's value: the root is monotone and
  // correctly rounded, the same bits), a pair's half its midpoint bound less the radii
  // (segment_pair_distance_lower_bound() less the radii, in its operations' order). Filled when the
  // block first needs them. (Kept per thread: with many pairs they are too large to allocate at
  // every call.)
  const std::size_t entry_count = links + pairs;
  thread_local std::vector<double> lane_gaps;
  thread_local std::vector<std::int64_t> tight;
  bool lanes_ready = false;
  std::size_t block_samples = 0;  // the current block's
  auto fill_lanes = [&] {
    lane_gaps.resize((kBatchSamples + 1) * entry_count);
    tight.resize(entry_count);
    for (std::size_t l = 0; l < links; ++l) {
      lane_gaps[l] = std::sqrt(previous_link_gap2[l]);
      for (std::size_t k = 0; k < block_samples; ++k)
        lane_gaps[(k + 1) * entry_count + l] = std::sqrt(link_gap2[l * kBatchSamples + k]);
    }
    for (std::size_t p = 0; p < pairs; ++p) {
      const double ru = pair_radius_u_[p], rv = pair_radius_v_[p];
      lane_gaps[links + p] = previous_half_apart[p] - ru - rv;
      for (std::size_t k = 0; k < block_samples; ++k)
        lane_gaps[(k + 1) * entry_count + links + p] = half_apart[p * kBatchSamples + k] - ru - rv;
    }
    lanes_ready = true;
  };
  // Each entry's exact distance at sample i (in exact_at[i % 2], so that an interval's later
  // sample serves as the next one's earlier), computed when needed; for two spheres their bound is
  // their distance, to the bit: it is half of |2 a - 2 b|, and scaling by 2 commutes with rounding
  // (every operation on the way, the square root included).
  struct Exact {
    std::size_t sample = SIZE_MAX;
    double value = 0.0;
  };
  thread_local std::array<std::vector<Exact>, 2> exact_at;
  bool exact_ready = false;  // exact_at cleared for this call
  auto exact = [&](std::size_t e, std::size_t i, std::size_t lane, bool earlier) {
    Exact& x = exact_at[i % 2][e];
    if (x.sample == i) return x.value;
    x.sample = i;
    if (e < links) {
      const LinkCapsule& link = capsules_[e];
      x.value = checker_->link_distance_lower_bound(e, point(link.a, lane, earlier), point(link.b, lane, earlier));
    } else if (pair_of_spheres_[e - links]) {
      x.value = lane_gaps[(earlier ? lane : lane + 1) * entry_count + e];
    } else {
      const CapsulePair& pair = s.self_pairs[e - links];
      const LinkCapsule &u = capsules_[pair[0]], &v = capsules_[pair[1]];
      x.value = segment_pair_distance(point(u.a, lane, earlier), point(u.b, lane, earlier),
                                      point(v.a, lane, earlier), point(v.b, lane, earlier))
                    .distance -
                u.radius - v.radius;
    }
    return x.value;
  };
  // Does every link and pair stay clear over [t_(i-1), t_i] (lane k of the block) at the speeds
  // link_speeds() left? First by their gaps (a vector loop), then, for those it leaves, by their
  // exact distances, in entry order.
  auto each_clear = [&](std::size_t i, std::size_t k, double h) {
    if (!lanes_ready) fill_lanes();
    if (!exact_ready) {
      for (std::vector<Exact>& at : exact_at) at.assign(entry_count, Exact{});
      exact_ready = true;
    }
    const double* const before = lane_gaps.data() + k * entry_count;
    if (!loops.tight(before, before + entry_count, entry_speed.data(), h, kMargin, entry_count, tight.data()))
      return true;
    for (std::size_t e = 0; e < entry_count; ++e)
      if (tight[e] && !(exact(e, i - 1, k, true) + exact(e, i, k, false) - kMargin > entry_speed[e] * h)) return false;
    return true;
  };
  for (std::size_t first = 0; first < m; first += kBatchSamples) {
    const std::size_t count = std::min(kBatchSamples, m - first);
    block_samples = count;
    lanes_ready = false;
    if (blocks.empty()) {
      sample_block(g, first, count, qb);
      s.robot.arm_points(qb, computed);
    } else {
      block = &blocks[first / kBatchSamples];
    }
    const ArmBatch& ab = *block;
    // Squared gaps, the smallest over links and boxes, as vector loops across the vectors that hold
    // the block's samples (the lanes past the samples are filler, copies of the last, and never read).
    const std::size_t lanes = vector_lanes(count);
    for (std::size_t k = 0; k < lanes; ++k) gap[k] = std::numeric_limits<double>::infinity();
    for (std::size_t l = 0; l < links; ++l) {
      const LinkCapsule& link = capsules_[l];
      double* const link_gap = link_gap2 + l * kBatchSamples;
      for (std::size_t k = 0; k < lanes; ++k) link_gap[k] = std::numeric_limits<double>::infinity();
      const certify_kernels::Ends ends = block_ends(ab, link);
      certify_kernels::least_box_gaps(loops, contact_tree_, boxes, ends, lanes, link_gap);
      loops.lower(link_gap, lanes, gap);
    }
    for (std::size_t k = 0; k < count; ++k) gap[k] = std::sqrt(gap[k]);
    // The smallest midpoint gap over the pairs: every point of a segment is within half its length
    // of its midpoint.
    for (std::size_t k = 0; k < lanes; ++k) pair_gap[k] = std::numeric_limits<double>::infinity();
    for (std::size_t p = 0; p < pairs; ++p) {
      const CapsulePair& pair = s.self_pairs[p];
      const LinkCapsule &u = capsules_[pair[0]], &v = capsules_[pair[1]];
      loops.pair_gaps(block_ends(ab, u), block_ends(ab, v), pair_of_spheres_[p] != 0, u.radius + v.radius, lanes,
                      half_apart + p * kBatchSamples, pair_gap);
    }
    for (std::size_t k = 0; k < count; ++k) {
      const std::size_t i = first + k;
      const double b = time_at(i);
      if (i > 0) {
        const double a = previous_time, h = b - a;
        const double links_clear = previous_gap + gap[k] - kMargin, pairs_clear = previous_pair_gap + pair_gap[k] - kMargin;
        if (!(links_clear > c.speed_bound * h) || (pairs > 0 && !(pairs_clear > top_rate * h))) {
          LinkSpeeds speeds;
          const double fastest = link_speeds(a, b, speeds);
          const bool clear = (links_clear > speeds.any_point * h && (pairs == 0 || pairs_clear > fastest * h)) ||
                             each_clear(i, k, h);
          if (!clear && !advance(a, b)) return c;
        }
      }
      previous_gap = gap[k];
      previous_pair_gap = pair_gap[k];
      previous_time = b;
    }
    for (std::size_t p = 0; p < points; ++p) previous_arm[p] = ab.point(p, count - 1);
    for (std::size_t l = 0; l < links; ++l) previous_link_gap2[l] = link_gap2[l * kBatchSamples + count - 1];
    for (std::size_t p = 0; p < pairs; ++p) previous_half_apart[p] = half_apart[p * kBatchSamples + count - 1];
  }
  return c;
}

}  // namespace sextic
