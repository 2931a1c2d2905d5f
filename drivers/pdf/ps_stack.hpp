// A small compiler from arithmetic expressions to PostScript calculator code (PDF function type
// 4), which has a stack and no variables. Expressions are trees with constants folded; `keep`
// evaluates one onto the stack as a slot that later expressions read with `index`, and `retain`
// drops the slots no longer needed (`roll pop`), so the stack stays short.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace catoptric::drivers {

struct PsNode;
using PsExpr = std::shared_ptr<const PsNode>;

struct PsNode {
  enum Kind { kConst, kSlot, kOp, kMax0, kPow, kNearRoot } kind = kConst;
  double value = 0;     // kConst; kPow: the exponent
  int slot = -1;        // kSlot
  const char* op = "";  // kOp: add sub mul div sqrt
  std::vector<PsExpr> args;
};

PsExpr ps_num(double v);
PsExpr operator+(const PsExpr& a, const PsExpr& b);
PsExpr operator-(const PsExpr& a, const PsExpr& b);
PsExpr operator*(const PsExpr& a, const PsExpr& b);
PsExpr operator/(const PsExpr& a, const PsExpr& b);
PsExpr ps_sqrt(const PsExpr& a);
PsExpr ps_max0(const PsExpr& a);                  // max(a, 0)
PsExpr ps_pow(const PsExpr& a, double exponent);  // a^exponent, a >= 0
// disc >= 0 ? c / (b + sqrt(disc)) : b: the near root of a ray-sphere hit without cancellation,
// or the point of closest approach where the ray misses.
PsExpr ps_near_root(const PsExpr& disc, const PsExpr& b, const PsExpr& c);

// PDF number syntax: no exponent, at most 12 decimals and kPsNumberChars characters (fewer
// decimals as the integer part grows; Ghostscript rejects 17 or more), trailing zeros dropped.
inline constexpr int kPsNumberChars = 15;
std::string ps_number(double v);

class PsStack {
 public:
  explicit PsStack(int inputs);  // the function's inputs, bottom first, as slots 0..inputs-1
  PsExpr input(int k) const;
  // Evaluates `e` onto the stack; the result is a slot (constants and slots stay as they are).
  PsExpr keep(const PsExpr& e);
  // Drops every slot but those in `live`.
  void retain(const std::vector<PsExpr>& live);
  // Leaves exactly `outputs` on the stack, in order: the program's result.
  void finish(const std::vector<PsExpr>& outputs);
  const std::string& code() const { return out_; }
  size_t max_depth() const { return max_; }

 private:
  void emit(const PsExpr& e);
  void word(const std::string& w);
  void pushed(int n);  // n values more on top of the slots (may be negative)
  int depth_of(int slot) const;
  std::vector<int> slots_;  // slot ids on the stack, bottom first
  int extra_ = 0;           // values above the slots: an expression being evaluated
  int next_slot_ = 0;
  size_t max_ = 0;
  std::string out_;
};

}  // namespace catoptric::drivers
