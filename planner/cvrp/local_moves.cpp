#include "planner/cvrp/local_moves.hpp"

#include <algorithm>
#include <utility>

namespace relayfleet::cvrp {
namespace {

constexpr double kImprovement = 1e-7;  // m; smaller gains are rounding noise
constexpr int kMaxChain = 3;           // customers moved together by a relocation

using Route = std::vector<int>;

// route[from..to) reversed.
Route reversed(const Route& route, int from, int to) {
  return Route(route.rbegin() + (static_cast<int>(route.size()) - to),
               route.rbegin() + (static_cast<int>(route.size()) - from));
}

Route concat(Route a, const Route& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

Route slice(const Route& route, int from, int to) {
  return Route(route.begin() + from, route.begin() + to);
}

}  // namespace

LocalMoves::LocalMoves(const std::vector<std::vector<int>>& neighbours,
                       const std::vector<std::vector<double>>& distances, int granular)
    : neighbours_(&neighbours),
      distances_(&distances),
      granular_(granular),
      queued_(neighbours.size(), 0) {}

void LocalMoves::activate(int c) {
  if (c <= 0 || queued_[c]) return;
  queued_[c] = 1;
  queue_.push_back(c);
}

void LocalMoves::touch(RouteSet& s, int c) {
  if (c <= 0 || s.route_of(c) < 0) return;
  activate(c);
  activate(s.prev(c));
  activate(s.next(c));
}

long long LocalMoves::run(RouteSet& s, bool timed, std::chrono::steady_clock::time_point deadline) {
  long long moves = 0;
  int pops = 0;
  while (head_ < queue_.size()) {
    if (timed && (++pops & 255) == 0 && std::chrono::steady_clock::now() >= deadline) break;
    const int u = queue_[head_++];
    queued_[u] = 0;
    if (s.route_of(u) < 0) continue;
    while (improve(s, u)) ++moves;
  }
  for (std::size_t k = head_; k < queue_.size(); ++k) queued_[queue_[k]] = 0;
  queue_.clear();
  head_ = 0;
  return moves;
}

bool LocalMoves::improve(RouteSet& s, int u) {
  const std::vector<int>& candidates = (*neighbours_)[u];
  const std::vector<double>& distances = (*distances_)[u];
  const int count = std::min<int>(granular_, static_cast<int>(candidates.size()));
  // The chains starting at u and what taking each out saves, shared by every v.
  const std::vector<int>& route = s.route(s.route_of(u));
  const int first = s.pos_of(u), pp = s.prev(u);
  chains_ = std::min<int>(kMaxChain, static_cast<int>(route.size()) - first);
  for (int k = 0; k < chains_; ++k) {
    const int e = route[first + k];
    chain_end_[k] = e;
    chain_next_[k] = s.next(e);
    chain_removal_[k] = s.d_prev(u) + s.d_next(e) - s.d(pp, chain_next_[k]);
    chain_load_[k] = s.load_through(e) - s.load_through(u) + s.demand(u);
  }
  for (int i = 0; i < count; ++i) {
    const int v = candidates[i];
    if (s.route_of(v) < 0) continue;
    const double uv = distances[i];
    if (try_chain(s, u, v, uv) || try_swap(s, u, v)) return true;
    if (s.route_of(u) == s.route_of(v) ? try_two_opt(s, u, v, uv) : try_two_opt_star(s, u, v, uv)) {
      return true;
    }
  }
  return false;
}

// Relocates the chain route[pos(u) .. pos(u) + len) between a and b, the edge before or after v.
bool LocalMoves::try_chain(RouteSet& s, int u, int v, double uv) {
  const int ra = s.route_of(u), rb = s.route_of(v);
  const int first = s.pos_of(u);
  const int pp = s.prev(u);
  const auto in_chain = [&](int c, int len) {
    return c > 0 && s.route_of(c) == ra && s.pos_of(c) >= first && s.pos_of(c) < first + len;
  };
  for (int len = 1; len <= chains_; ++len) {
    const int e = chain_end_[len - 1];
    if (e == v) break;
    if (ra != rb && s.load(rb) + chain_load_[len - 1] > s.capacity()) break;
    const int nn = chain_next_[len - 1];
    const double removal = chain_removal_[len - 1];
    for (int side = 0; side < 2; ++side) {
      const int a = side == 0 ? v : s.prev(v);
      const int b = side == 0 ? s.next(v) : v;
      if (in_chain(a, len) || in_chain(b, len)) continue;
      const double base = -(side == 0 ? s.d_next(v) : s.d_prev(v)) - removal;
      // u next to v (forward after v, backward before v) costs uv; each other edge is >= 0.
      double forward = 1e300, backward = 1e300;
      if (side == 0) {
        if (base + uv < -kImprovement) forward = base + uv + s.d(e, b);
        if (len > 1 && base < -kImprovement) backward = base + s.d(a, e) + s.d(u, b);
      } else {
        if (len == 1) {
          if (base + uv < -kImprovement) forward = base + s.d(a, u) + uv;
        } else {
          if (base < -kImprovement) forward = base + s.d(a, u) + s.d(e, b);
          if (base + uv < -kImprovement) backward = base + s.d(a, e) + uv;
        }
      }
      const double delta = std::min(forward, backward);
      if (delta > -kImprovement) continue;
      Route chain = slice(s.route(ra), first, first + len);
      if (backward < forward) std::reverse(chain.begin(), chain.end());
      Route rest = s.route(ra);
      rest.erase(rest.begin() + first, rest.begin() + first + len);
      Route target = ra == rb ? rest : s.route(rb);
      const int at =
          b == 0 ? static_cast<int>(target.size())
                 : static_cast<int>(std::find(target.begin(), target.end(), b) - target.begin());
      target.insert(target.begin() + at, chain.begin(), chain.end());
      if (ra != rb) s.set_route(ra, std::move(rest));
      s.set_route(rb, std::move(target));
      for (int c : {u, e, pp, nn, a, b}) touch(s, c);
      return true;
    }
  }
  return false;
}

bool LocalMoves::try_swap(RouteSet& s, int u, int v) {
  const int ra = s.route_of(u), rb = s.route_of(v);
  const int pu = s.prev(u), nu = s.next(u), pv = s.prev(v), nv = s.next(v);
  if (ra == rb && (nu == v || nv == u)) return false;
  if (ra != rb && (s.load(ra) - s.demand(u) + s.demand(v) > s.capacity() ||
                   s.load(rb) - s.demand(v) + s.demand(u) > s.capacity())) {
    return false;
  }
  const double removed = s.d_prev(u) + s.d_next(u) + s.d_prev(v) + s.d_next(v);
  const double delta = s.d(pu, v) + s.d(v, nu) + s.d(pv, u) + s.d(u, nv) - removed;
  if (delta > -kImprovement) return false;
  const int iu = s.pos_of(u), iv = s.pos_of(v);
  if (ra == rb) {
    Route route = s.route(ra);
    std::swap(route[iu], route[iv]);
    s.set_route(ra, std::move(route));
  } else {
    Route a = s.route(ra), b = s.route(rb);
    std::swap(a[iu], b[iv]);
    s.set_route(ra, std::move(a));
    s.set_route(rb, std::move(b));
  }
  for (int c : {u, v}) touch(s, c);
  return true;
}

// Within one route: reverse the part between u and v so that u and v become adjacent.
bool LocalMoves::try_two_opt(RouteSet& s, int u, int v, double uv) {
  const int r = s.route_of(u);
  const int iu = s.pos_of(u), iv = s.pos_of(v);
  if (iu + 1 == iv || iv + 1 == iu) return false;
  const int x = s.next(u), y = s.next(v), pu = s.prev(u), pv = s.prev(v);
  // After: edges (u, v), (x, y); before: edges (pu, pv), (u, v).
  const double after_base = uv - s.d_next(u) - s.d_next(v);
  const double before_base = uv - s.d_prev(u) - s.d_prev(v);
  const double after = after_base < -kImprovement ? after_base + s.d(x, y) : 1e300;
  const double before = before_base < -kImprovement ? before_base + s.d(pu, pv) : 1e300;
  if (std::min(after, before) > -kImprovement) return false;
  Route route = s.route(r);
  const int lo = std::min(iu, iv), hi = std::max(iu, iv);
  if (after <= before) {
    std::reverse(route.begin() + lo + 1, route.begin() + hi + 1);
  } else {
    std::reverse(route.begin() + lo, route.begin() + hi);
  }
  s.set_route(r, std::move(route));
  for (int c : {u, v, x, y, pu, pv}) touch(s, c);
  return true;
}

// Between two routes: exchange their tails (or a head and a reversed head) so that u and v
// become adjacent.
bool LocalMoves::try_two_opt_star(RouteSet& s, int u, int v, double uv) {
  const int ra = s.route_of(u), rb = s.route_of(v);
  const long long cap = s.capacity();
  const long long la = s.load(ra), lb = s.load(rb);
  const long long cu = s.load_through(u), cv = s.load_through(v);
  const long long qu = s.demand(u), qv = s.demand(v);
  const int x = s.next(u), y = s.next(v), pu = s.prev(u), pv = s.prev(v);
  // Each kind removes two cached edges and adds (u, v) and one more edge (>= 0).
  const double pu_u = s.d_prev(u), u_x = s.d_next(u), pv_v = s.d_prev(v), v_y = s.d_next(v);
  const auto gain = [&](bool fits, double removed, int i, int j) {
    return fits && uv - removed < -kImprovement ? uv - removed + s.d(i, j) : 0.0;
  };
  double delta[4];
  delta[0] = gain(cu + (lb - cv + qv) <= cap && (cv - qv) + (la - cu) <= cap, u_x + pv_v, pv, x);
  delta[1] = gain((cu - qu) + (lb - cv) <= cap && cv + (la - cu + qu) <= cap, pu_u + v_y, pu, y);
  delta[2] = gain(cu + cv <= cap && (la - cu) + (lb - cv) <= cap, u_x + v_y, x, y);
  delta[3] = gain((cu - qu) + (cv - qv) <= cap && (la - cu + qu) + (lb - cv + qv) <= cap,
                  pu_u + pv_v, pu, pv);
  const int best = static_cast<int>(std::min_element(delta, delta + 4) - delta);
  if (delta[best] > -kImprovement) return false;
  const Route& a = s.route(ra);
  const Route& b = s.route(rb);
  const int na = static_cast<int>(a.size()), nb = static_cast<int>(b.size());
  const int iu = s.pos_of(u), iv = s.pos_of(v);
  Route new_a, new_b;
  switch (best) {
    case 0:
      new_a = concat(slice(a, 0, iu + 1), slice(b, iv, nb));
      new_b = concat(slice(b, 0, iv), slice(a, iu + 1, na));
      break;
    case 1:
      new_a = concat(slice(a, 0, iu), slice(b, iv + 1, nb));
      new_b = concat(slice(b, 0, iv + 1), slice(a, iu, na));
      break;
    case 2:
      new_a = concat(slice(a, 0, iu + 1), reversed(b, 0, iv + 1));
      new_b = concat(reversed(a, iu + 1, na), slice(b, iv + 1, nb));
      break;
    default:
      new_a = concat(slice(a, 0, iu), reversed(b, 0, iv));
      new_b = concat(reversed(a, iu, na), slice(b, iv, nb));
      break;
  }
  s.set_route(ra, std::move(new_a));
  s.set_route(rb, std::move(new_b));
  for (int c : {u, v, x, y, pu, pv}) touch(s, c);
  return true;
}

}  // namespace relayfleet::cvrp
