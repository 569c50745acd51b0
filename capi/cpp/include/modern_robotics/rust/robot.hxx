// The Rust backend's bodies of <modern_robotics/robot.hpp> (the declarations and their
// documentation are there): mr::RobotFromURDF, mr::RobotToJSON and mr::RobotFromJSON over
// the C ABI's `mr_robot`, so the Rust crate imports, writes and reads. Included by that
// header when MR_BACKEND_RUST is 1; not to be included directly.
#ifndef MODERN_ROBOTICS_RUST_ROBOT_HXX
#define MODERN_ROBOTICS_RUST_ROBOT_HXX

#include <armadillo>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include "modern_robotics/detail/capi_bridge.hpp"
#include "modern_robotics/detail/robot_json_check.hpp"
#include "modern_robotics/errors.hpp"

namespace mr {

namespace detail {

/// Owns an `mr_robot` for the duration of a conversion.
class RobotHandle {
 public:
  RobotHandle() = default;
  RobotHandle(const RobotHandle&) = delete;
  RobotHandle& operator=(const RobotHandle&) = delete;
  ~RobotHandle() { mr_robot_free(p); }
  mr_robot* p = nullptr;  ///< the handle (null until a successful import)
};

/// One of the robot's strings through the two-step (size, then copy) getters.
template <typename Getter>
std::string robot_string(Getter get) {
  std::size_t len = 0;
  check(get(nullptr, 0, &len));
  std::string s(len + 1, '\0');
  check(get(&s[0], s.size(), &len));
  s.resize(len);
  return s;
}

}  // namespace detail

namespace detail {

/// The parts of an imported robot, copied out of the handle.
inline Robot robot_of(const RobotHandle& h) {
  Robot r;
  std::size_t n = 0;
  check(mr_robot_dof(h.p, &n));
  r.name = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_name(h.p, buf, cap, len); });
  r.base = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_base(h.p, buf, cap, len); });
  r.tip = detail::robot_string(
      [&](char* buf, std::size_t cap, std::size_t* len) { return mr_robot_tip(h.p, buf, cap, len); });
  for (std::size_t i = 0; i < n; ++i)
    r.joints.push_back(detail::robot_string([&](char* buf, std::size_t cap, std::size_t* len) {
      return mr_robot_joint_name(h.p, i, buf, cap, len);
    }));
  std::vector<mr_joint_type> types(n);
  detail::check(mr_robot_types(h.p, types.data(), n));
  for (mr_joint_type ty : types)
    r.types.push_back(ty == MR_JOINT_REVOLUTE     ? JointType::Revolute
                      : ty == MR_JOINT_CONTINUOUS ? JointType::Continuous
                                                  : JointType::Prismatic);
  r.M.set_size(4, 4);
  detail::check(mr_robot_m(h.p, r.M.memptr(), r.M.n_elem));
  r.Slist.set_size(6, n);
  detail::check(mr_robot_slist(h.p, r.Slist.memptr(), r.Slist.n_elem));
  r.Blist.set_size(6, n);
  detail::check(mr_robot_blist(h.p, r.Blist.memptr(), r.Blist.n_elem));
  std::vector<double> buf(36 * (n + 1));
  detail::check(mr_robot_mlist(h.p, buf.data(), buf.size()));
  for (std::size_t i = 0; i <= n; ++i) r.Mlist.emplace_back(&buf[16 * i], 4, 4);
  detail::check(mr_robot_glist(h.p, buf.data(), buf.size()));
  for (std::size_t i = 0; i < n; ++i) r.Glist.emplace_back(&buf[36 * i], 6, 6);
  r.g.set_size(3);
  detail::check(mr_robot_g(h.p, r.g.memptr(), 3));
  r.lower.set_size(n);
  r.upper.set_size(n);
  r.velocity.set_size(n);
  r.effort.set_size(n);
  detail::check(mr_robot_limits(h.p, r.lower.memptr(), r.upper.memptr(), r.velocity.memptr(),
                                r.effort.memptr(), n));
  return r;
}


/// A robot's fields as JSON with every double written exactly (%.17g), for the crate to
/// read back: RobotToJSON on this backend is `Robot::from_json` then `Robot::to_json`.
inline std::string robot_exact_json(const Robot& r);

}  // namespace detail

inline Robot RobotFromURDF(const std::string& text_or_path, const UrdfOptions& options) {
  mr_urdf_options o;
  detail::check(mr_urdf_options_default(&o));
  o.base = options.base.empty() ? nullptr : options.base.c_str();
  o.tip = options.tip.empty() ? nullptr : options.tip.c_str();
  o.inertia = options.inertia == InertiaCheck::strict  ? MR_INERTIA_STRICT
              : options.inertia == InertiaCheck::as_is ? MR_INERTIA_AS_IS
                                                       : -1;
  std::vector<const char*> names;
  std::vector<double> values;
  names.reserve(options.lock.size());
  values.reserve(options.lock.size());
  for (const auto& [name, value] : options.lock) {
    names.push_back(name.c_str());
    values.push_back(value);
  }
  o.lock_len = names.size();
  o.lock_names = names.empty() ? nullptr : names.data();
  o.lock_values = values.empty() ? nullptr : values.data();
  detail::RobotHandle h;
  if (text_or_path.find('<') != std::string::npos)
    detail::check(mr_robot_from_urdf_opts(text_or_path.c_str(), &o, &h.p));
  else
    detail::check(mr_robot_from_urdf_file_opts(text_or_path.c_str(), &o, &h.p));
  return detail::robot_of(h);
}

inline Robot RobotFromURDF(const std::string& text_or_path, const std::string& base,
                           const std::string& tip) {
  UrdfOptions options;
  options.base = base;
  options.tip = tip;
  return RobotFromURDF(text_or_path, options);
}

inline Robot RobotFromJSON(const std::string& text) {
  if (text.find('\0') != std::string::npos)
    throw invalid_value("RobotFromJSON: not JSON: a NUL character in the text");
  detail::RobotHandle h;
  detail::check(mr_robot_from_json(text.c_str(), &h.p));
  return detail::robot_of(h);
}

inline std::string RobotToJSON(const Robot& robot) {
  detail::robot_json_check(robot);
  detail::RobotHandle h;
  detail::check(mr_robot_from_json(detail::robot_exact_json(robot).c_str(), &h.p));
  return detail::robot_string([&](char* buf, std::size_t cap, std::size_t* len) {
    return mr_robot_to_json(h.p, buf, cap, len);
  });
}

namespace detail {


inline std::string robot_exact_json(const Robot& r) {
  std::string o;
  auto num = [&](double x) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", x);
    o += buf;
  };
  auto str = [&](const std::string& s) {
    o += '"';
    for (unsigned char c : s) {
      if (c == '"' || c == '\\') {
        o += '\\';
        o += static_cast<char>(c);
      } else if (c < 0x20) {
        char buf[8];
        std::snprintf(buf, sizeof buf, "\\u%04x", c);
        o += buf;
      } else {
        o += static_cast<char>(c);
      }
    }
    o += '"';
  };
  auto mat = [&](const arma::mat& m) {
    o += '[';
    for (arma::uword i = 0; i < m.n_rows; ++i) {
      o += i ? ",[" : "[";
      for (arma::uword j = 0; j < m.n_cols; ++j) {
        if (j) o += ',';
        num(m(i, j));
      }
      o += ']';
    }
    o += ']';
  };
  auto mats = [&](const std::vector<arma::mat>& l) {
    o += '[';
    for (std::size_t k = 0; k < l.size(); ++k) {
      if (k) o += ',';
      mat(l[k]);
    }
    o += ']';
  };
  auto lim = [&](const arma::vec& v) {
    o += '[';
    for (arma::uword k = 0; k < v.n_elem; ++k) {
      if (k) o += ',';
      if (std::isfinite(v(k))) num(v(k));
      else o += "null";
    }
    o += ']';
  };
  o += "{\"name\":";
  str(r.name);
  o += ",\"base\":";
  str(r.base);
  o += ",\"tip\":";
  str(r.tip);
  o += ",\"n\":" + std::to_string(r.joints.size()) + ",\"joints\":[";
  for (std::size_t k = 0; k < r.joints.size(); ++k) {
    if (k) o += ',';
    str(r.joints[k]);
  }
  o += "],\"types\":[";
  for (std::size_t k = 0; k < r.types.size(); ++k) {
    if (k) o += ',';
    o += r.types[k] == JointType::Revolute     ? "\"revolute\""
         : r.types[k] == JointType::Continuous ? "\"continuous\""
                                               : "\"prismatic\"";
  }
  o += "],\"M\":";
  mat(r.M);
  o += ",\"Slist\":";
  mat(r.Slist);
  o += ",\"Blist\":";
  mat(r.Blist);
  o += ",\"Mlist\":";
  mats(r.Mlist);
  o += ",\"Glist\":";
  mats(r.Glist);
  o += ",\"lower\":";
  lim(r.lower);
  o += ",\"upper\":";
  lim(r.upper);
  o += ",\"velocity\":";
  lim(r.velocity);
  o += ",\"effort\":";
  lim(r.effort);
  o += ",\"g\":[";
  for (arma::uword k = 0; k < 3; ++k) {
    if (k) o += ',';
    num(r.g(k));
  }
  o += "]}";
  return o;
}

}  // namespace detail
}  // namespace mr

#endif  // MODERN_ROBOTICS_RUST_ROBOT_HXX
