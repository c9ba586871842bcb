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

#include "exactgrasp/engine/engine.hpp"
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
  int dot_sign(std::size_t a, std::size_t b) const {
    return check("dot sign", a, b, b, f_.dot_sign(a, b), e_.dot_sign(a, b));
  }
  struct FrameRow {
    DoubleSigns::FrameRow f;
    WrenchTable::FrameRow e;
    std::size_t il, ir;
  };
  FrameRow frame_row(std::size_t il, std::size_t ir) const { return {f_.frame_row(il, ir), e_.frame_row(il, ir), il, ir}; }
  int frame_sign(const FrameRow& r, std::size_t w) const {
    return check("frame sign", w, r.il, r.ir, f_.frame_sign(r.f, w), e_.frame_sign(r.e, w));
  }
  void decide(Decision d) const { current_ = d; }
  // One evaluation of a condition's row (engine.hpp `Condition`): the signs it asks are also
  // counted against it; it disagrees when one of them does.
  void condition(Condition c, unsigned row, std::uint32_t anchor, std::uint32_t c1, std::uint32_t c2,
                 std::uint32_t c3) const {
    cond_ = {c, row, anchor, {c1, c2, c3}};
    in_cond_ = true;
    cond_flagged_ = false;
    ++rows_[static_cast<std::size_t>(c)][row].evaluations;
  }
  void condition_end() const { in_cond_ = false; }

  struct RowCount {
    std::uint64_t evaluations = 0, disagreements = 0;
  };
  static constexpr std::size_t kMaxRows = 9;  // rows 1..8, row 0: no row matched the classes
  using RowCounts = std::array<std::array<RowCount, kMaxRows>, static_cast<std::size_t>(Condition::kCount)>;
  struct ConditionDisagreement {
    Condition condition;
    unsigned row;
    std::uint32_t anchor;
    std::array<std::uint32_t, 3> contacts;
    ShadowDisagreement sign;  // the first sign of the evaluation that disagreed
  };
  const RowCounts& row_counts() const { return rows_; }
  const std::vector<ConditionDisagreement>& kept_conditions() const { return kept_cond_; }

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
      if (in_cond_ && !cond_flagged_) {
        cond_flagged_ = true;
        ++rows_[static_cast<std::size_t>(cond_.condition)][cond_.row].disagreements;
        if (kept_cond_.size() < kKept)
          kept_cond_.push_back({cond_.condition, cond_.row, cond_.anchor, cond_.contacts,
                                {current_, what, {a, b, c}, fast, exact}});
      }
    }
    return fast;
  }
  struct Current {
    Condition condition = Condition::kA1;
    unsigned row = 0;
    std::uint32_t anchor = 0;
    std::array<std::uint32_t, 3> contacts{};
  };
  mutable Current cond_;
  mutable bool in_cond_ = false, cond_flagged_ = false;
  mutable RowCounts rows_{};
  mutable std::vector<ConditionDisagreement> kept_cond_;
  const DoubleSigns& f_;
  const WrenchTable& e_;
  mutable Decision current_ = Decision::kPairs;
  mutable std::array<Count, static_cast<std::size_t>(Decision::kCount)> counts_{};
  mutable std::vector<ShadowDisagreement> kept_;
};
static_assert(EngineKernel<ShadowKernel>);

// A whole shadow run: the fast engine's grasps, the exact engine's, and the decision counts.
struct ShadowReport {
  std::size_t arity = 3;
  std::array<ShadowKernel::Count, static_cast<std::size_t>(Decision::kCount)> counts{};
  std::vector<ShadowDisagreement> kept;
  ShadowKernel::RowCounts rows{};  // per condition and row
  std::vector<ShadowKernel::ConditionDisagreement> kept_conditions;
  std::uint64_t disagreements = 0;
  std::vector<std::vector<std::uint32_t>> fast_grasps, missing, extra;  // missing/extra: fast vs exact
  std::size_t agree = 0;
};

// The engine runs Case (b) in `case_b` (as `enumerate --engine fast --case-b`).
ShadowReport run_shadow(const ContactSet& set, double tolerance, bool pairs, CaseBMode case_b = CaseBMode::rows);

// "A.2 row 5, anchor 0, contacts 1 3: sign det[w_1l, w_3r, w_0l]: fast 0 / exact 1", and a sign alone.
std::string condition_disagreement_text(const ShadowKernel::ConditionDisagreement& d);
std::string disagreement_text(const ShadowDisagreement& d);

// Text report (docs/fast.md) and its JSON form.
std::string shadow_text(const ShadowReport& r, std::size_t max_listed = 10);
nlohmann::json shadow_json(const ShadowReport& r);

}  // namespace exactgrasp::fast
