// The Ferrari–Canny epsilon of a grasp, exactly (docs/quality.md): eps_L1 (the hull of the union of
// the contacts' boundary wrenches) and eps_Linf (their Minkowski sum), with the torque reference
// point, the torque scale and the force normalisation as parameters.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "exactgrasp/exact/certificate.hpp"
#include "exactgrasp/exact/contact.hpp"

namespace exactgrasp {

enum class QualityMetric { L1, Linf };
enum class ForceNormalisation { None, UnitNormal, UnitEdge };

// The parameters of docs/quality.md: wrench (f_x, f_y, ((p − center) × f) / ρ).
struct QualityParams {
  QualityMetric metric = QualityMetric::L1;
  Vec2 center{Q(0), Q(0)};
  Q torque_scale = 1;       // ρ > 0 (ignored with max_radius)
  bool max_radius = false;  // ρ = the largest |p − center| over the set's contacts (GraspIt!-like)
  ForceNormalisation normalisation = ForceNormalisation::UnitNormal;
  int digits = 20;          // the enclosure of eps: width 10^-digits
};

// eps itself, exactly, for comparisons (ranking, thresholds): eps² as a rational, or for
// square-root wrenches as an exact algebraic quotient (CORE::Expr, hidden in quality.cpp).
class ExactEps {
 public:
  // sign(eps − other), exact (two algebraic values that are equal compare 0).
  int compare(const ExactEps& other) const;
  // sign(eps − r), exact.
  int compare(const Q& r) const;

  struct Rep;
  std::shared_ptr<const Rep> rep;  // null: eps = 0
};

// The quality of one grasp. Every field is exact; `approx` is for people only.
struct Quality {
  bool fc = false;         // eps > 0
  bool rational = true;    // the wrenches are rational: eps2 is exact
  Q eps2;                  // eps² (rational only; 0 when not fc)
  std::optional<Q> eps;    // eps itself when it is rational (eps2 a rational square, or 0)
  Q lower, upper;          // certified: lower <= eps <= upper, upper − lower <= 10^-digits
  int digits = 0;
  // The closest facet (fc only): its three points, named as in point_name(), and (rational only)
  // its plane normal·x = offset with the normal outward and offset > 0.
  std::array<std::size_t, 3> facet{};
  Wrench normal;
  Q offset;
  std::size_t points = 0;  // how many points the hull was built from
  double approx = 0;       // eps, rounded, for people
  ExactEps exact;          // eps for exact comparisons
};

// eps of `grasp` (contact indices into `set`, any number >= 1) by the exact hull path. Throws
// std::invalid_argument on parameters outside docs/quality.md (ρ <= 0, digits outside 0 … 1000).
Quality grasp_quality(const ContactSet& set, const Grasp& grasp, const QualityParams& params);

// The same by the independent oracle (support function over every candidate facet normal, no
// hull): must equal grasp_quality in every field but the facet (tests).
Quality grasp_quality_oracle(const ContactSet& set, const Grasp& grasp, const QualityParams& params);

// The name of point k of a grasp's hull ("w_3l" for L1; "w_0l+0+w_4r" for Linf: one summand
// per contact, 0 = the zero force), contacts numbered from index_base.
std::string quality_point_name(const Grasp& grasp, QualityMetric metric, std::size_t k, unsigned index_base = 0);

// The points of the grasp's wrench space (point k named by quality_point_name), each coordinate
// rounded to double: for pictures only (nothing is decided from them).
std::vector<std::array<double, 3>> quality_points_approx(const ContactSet& set, const Grasp& grasp,
                                                         const QualityParams& params);

// The largest |p − center| over the set's contacts, squared (GraspIt!'s max radius, squared).
Q max_radius_squared(const ContactSet& set, const Vec2& center);

// The grasps kept by a quality threshold and ranking (enumerate --min-quality/--top, Python
// fc_triples): positions into `grasps` of those with eps >= *min (all without min), then, with
// `top`, the *top of largest eps, best first, ties (equal eps exactly) in the order of `grasps`;
// without top in the order of `grasps`. `values` (if given) receives each kept grasp's Quality.
std::vector<std::size_t> rank_by_quality(const ContactSet& set, const std::vector<Grasp>& grasps,
                                         const QualityParams& params, const std::optional<Q>& min,
                                         const std::optional<std::uint64_t>& top, std::vector<Quality>* values = nullptr);

// A quality certificate (docs/quality.md "Certificates"): eps² = eps2 exactly, proved by the upper
// plane normal·x = offset (integers, offset >= 0, every point on its closed inner side, at distance²
// eps2) and, when eps2 > 0, the hull's boundary as outward triangles of point indices (the point k of
// quality_point_name), each a supporting plane at distance² >= eps2.
struct QualityCertificate {
  Q eps2;
  std::array<mpz_class, 3> normal;
  mpz_class offset;
  std::vector<std::array<std::size_t, 3>> facets;
};

// Why a certificate cannot be written: a wrench of `contact` (an index into the set; the set's size
// for --torque-scale max-radius) is irrational.
struct QualityNotRational : std::invalid_argument {
  QualityNotRational(std::size_t c, const std::string& why) : std::invalid_argument(why), contact(c) {}
  std::size_t contact;
};

// The certificate of `grasp` (ascending contact indices). Throws QualityNotRational where a square
// root is irrational, std::invalid_argument on parameters grasp_quality refuses.
QualityCertificate quality_certificate(const ContactSet& set, const Grasp& grasp, const QualityParams& params);

// The canonical text of quality certificates (docs/formats.md "Quality certificates"): the header
// "q ARITY N METRIC CX CY RHO NORM" and a grasp's line "e g.. E U0 U1 U2 H F a0 b0 c0 ...".
std::string quality_certificate_header(std::size_t arity, std::size_t n, const QualityParams& params);
std::string quality_certificate_line(const Grasp& grasp, const QualityCertificate& cert);

// "center (X, Y), torque scale R, normalise N": the parameters in words, for reports.
std::string quality_parameters_text(const QualityParams& p);
// floor(q·10^digits)/10^digits as a fixed-point decimal with exactly `digits` digits after the point.
std::string fixed_decimal(const Q& q, int digits);

// "L1" / "Linf", "normal" / "edge" / "none".
const char* metric_name(QualityMetric m);
const char* normalisation_name(ForceNormalisation n);

}  // namespace exactgrasp
