// Shadow mode: the fast engine with the exact conditions running alongside it, decision by
// decision. ShadowKernel answers every question of the engine from the double kernel (so the
// engine runs exactly as --engine fast does) and asks the exact, filtered kernel the same
// question on the same wrenches; each disagreement is counted under the decision it served
// (exact/engine.hpp `Decision`) and the first few are kept with the wrenches involved.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "exactgrasp/exact/engine.hpp"
#include "exactgrasp/exact/wrench_table.hpp"
#include "exactgrasp/fast/double_brute.hpp"

namespace exactgrasp::fast {

struct ShadowDisagreement {
  Decision decision;
  std::string question;  // e.g. "sign det[w_3l, w_5r, w_0l]"
  std::array<std::size_t, 3> wrenches;
  int fast_answer, exact_answer;
};

class ShadowKernel {
 public:
  static constexpr std::size_t kKept = 20;
  ShadowKernel(const DoubleSigns& f, const WrenchTable& e) : f_(f), e_(e) {}

  struct Pair {
    DoubleSigns::Pair f;
    WrenchTable::PairApprox e;
  };
  std::size_t contacts() const { return f_.contacts(); }
  Pair pair(std::size_t a, std::size_t b) const { return {f_.pair(a, b), e_.pair(a, b)}; }
  int orient(const Pair& p, std::size_t a, std::size_t b, std::size_t c) const {
    return check("sign det", a, b, c, f_.orient(p.f, a, b, c), e_.orient(p.e, a, b, c));
  }
  int orient(std::size_t a, std::size_t b, std::size_t c) const { return orient(pair(a, b), a, b, c); }
  bool parallel(std::size_t a, std::size_t b) const {
    return check("parallel", a, b, b, f_.parallel(a, b), e_.parallel(a, b)) != 0;
  }
  int coef_sign(std::size_t r, std::size_t p, std::size_t q) const {
    return check("coefficient sign", r, p, q, f_.coef_sign(r, p, q), e_.coef_sign(r, p, q));
  }
  void decide(Decision d) const { current_ = d; }

  struct Count {
    std::uint64_t decisions = 0, disagreements = 0;
  };
  const std::array<Count, static_cast<std::size_t>(Decision::kCount)>& counts() const { return counts_; }
  const std::vector<ShadowDisagreement>& kept() const { return kept_; }
  std::uint64_t total_disagreements() const {
    std::uint64_t t = 0;
    for (const auto& c : counts_) t += c.disagreements;
    return t;
  }

 private:
  int check(const char* what, std::size_t a, std::size_t b, std::size_t c, int fast, int exact) const {
    auto& n = counts_[static_cast<std::size_t>(current_)];
    ++n.decisions;
    if (fast != exact) {
      ++n.disagreements;
      if (kept_.size() < kKept) kept_.push_back({current_, what, {a, b, c}, fast, exact});
    }
    return fast;
  }
  const DoubleSigns& f_;
  const WrenchTable& e_;
  mutable Decision current_ = Decision::kPairs;
  mutable std::array<Count, static_cast<std::size_t>(Decision::kCount)> counts_{};
  mutable std::vector<ShadowDisagreement> kept_;
};

// A whole shadow run: the fast engine's grasps, the exact engine's, and the decision counts.
struct ShadowReport {
  std::size_t arity = 3;
  std::array<ShadowKernel::Count, static_cast<std::size_t>(Decision::kCount)> counts{};
  std::vector<ShadowDisagreement> kept;
  std::uint64_t disagreements = 0;
  std::vector<std::vector<std::uint32_t>> fast_grasps, missing, extra;  // missing/extra: fast vs exact
  std::size_t agree = 0;
};

ShadowReport run_shadow(const ContactSet& set, double tolerance, bool pairs);

// Text report (docs/fast.md) and its JSON form.
std::string shadow_text(const ShadowReport& r, std::size_t max_listed = 10);
nlohmann::json shadow_json(const ShadowReport& r);

}  // namespace exactgrasp::fast
