#include "pdf/ps_stack.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace catoptric::drivers {

namespace {

PsExpr make(PsNode n) {
  return std::make_shared<const PsNode>(std::move(n));
}
bool is_num(const PsExpr& e, double* v = nullptr) {
  if (e->kind != PsNode::kConst) return false;
  if (v) *v = e->value;
  return true;
}

PsExpr binary(const char* op, const PsExpr& a, const PsExpr& b) {
  double x, y;
  if (is_num(a, &x) && is_num(b, &y)) {
    const std::string o = op;
    return ps_num(o == "add" ? x + y : o == "sub" ? x - y : o == "mul" ? x * y : x / y);
  }
  PsNode n;
  n.kind = PsNode::kOp, n.op = op, n.args = {a, b};
  return make(std::move(n));
}

}  // namespace

PsExpr ps_num(double v) {
  PsNode n;
  n.kind = PsNode::kConst, n.value = v;
  return make(std::move(n));
}
PsExpr operator+(const PsExpr& a, const PsExpr& b) {
  double v;
  if (is_num(a, &v) && v == 0) return b;
  if (is_num(b, &v) && v == 0) return a;
  return binary("add", a, b);
}
PsExpr operator-(const PsExpr& a, const PsExpr& b) {
  double v;
  if (is_num(b, &v) && v == 0) return a;
  return binary("sub", a, b);
}
PsExpr operator*(const PsExpr& a, const PsExpr& b) {
  double v;
  if ((is_num(a, &v) && v == 0) || (is_num(b, &v) && v == 0)) return ps_num(0);
  if (is_num(a, &v) && v == 1) return b;
  if (is_num(b, &v) && v == 1) return a;
  return binary("mul", a, b);
}
PsExpr operator/(const PsExpr& a, const PsExpr& b) {
  return binary("div", a, b);
}
PsExpr ps_sqrt(const PsExpr& a) {
  double v;
  if (is_num(a, &v)) return ps_num(std::sqrt(v));
  PsNode n;
  n.kind = PsNode::kOp, n.op = "sqrt", n.args = {a};
  return make(std::move(n));
}
PsExpr ps_max0(const PsExpr& a) {
  double v;
  if (is_num(a, &v)) return ps_num(std::max(v, 0.0));
  PsNode n;
  n.kind = PsNode::kMax0, n.args = {a};
  return make(std::move(n));
}
PsExpr ps_pow(const PsExpr& a, double exponent) {
  double v;
  if (is_num(a, &v)) return ps_num(std::pow(v, exponent));
  if (exponent == 1) return a;
  PsNode n;
  n.kind = PsNode::kPow, n.value = exponent, n.args = {a};
  return make(std::move(n));
}
PsExpr ps_near_root(const PsExpr& disc, const PsExpr& b, const PsExpr& c) {
  PsNode n;
  n.kind = PsNode::kNearRoot, n.args = {disc, b, c};
  return make(std::move(n));
}

std::string ps_number(double v) {
  if (!std::isfinite(v))
    throw std::runtime_error("pdf driver: a non-finite number in a shading function");
  // At most kPsNumberChars characters: Ghostscript (10.0) drops a whole shading, with only
  // "error in pattern", when a number in its function has 17 or more (2435.820023479206, a
  // molecule's eye distance squared, did: 3AL1 drew 50 of its 483 balls). Twelve decimals at
  // most, fewer as the integer part grows; a number this large the field never needs.
  const double mag = std::fabs(v);
  if (mag >= 1e12) throw std::runtime_error("pdf driver: a number too large for a shading function");
  const int int_digits = mag < 1 ? 1 : int(std::floor(std::log10(mag))) + 1;
  char buf[64];
  // (Rounding may add an integer digit, 9.9999999999999 -> 10.000000000000: then one fewer.)
  for (int decimals = std::clamp(kPsNumberChars - 2 - int_digits, 0, 12);; --decimals) {
    const int n = std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    if (n <= kPsNumberChars || decimals == 0) break;
  }
  std::string s = buf;
  while (s.back() == '0') s.pop_back();
  if (s.back() == '.') s.pop_back();
  if (s == "-0") s = "0";
  return s;
}

PsStack::PsStack(int inputs) {
  for (int k = 0; k < inputs; ++k) slots_.push_back(next_slot_++);
  max_ = slots_.size();
}

PsExpr PsStack::input(int k) const {
  PsNode n;
  n.kind = PsNode::kSlot, n.slot = k;
  return make(std::move(n));
}

void PsStack::word(const std::string& w) {
  if (!out_.empty()) out_ += ' ';
  out_ += w;
}

void PsStack::pushed(int n) {
  extra_ += n;
  max_ = std::max(max_, slots_.size() + size_t(std::max(extra_, 0)));
}

int PsStack::depth_of(int slot) const {
  const auto it = std::find(slots_.begin(), slots_.end(), slot);
  if (it == slots_.end()) throw std::logic_error("ps_stack: a slot read after it was dropped");
  return int(slots_.end() - it) - 1 + extra_;
}

void PsStack::emit(const PsExpr& e) {
  switch (e->kind) {
    case PsNode::kConst:
      word(ps_number(e->value)), pushed(1);
      return;
    case PsNode::kSlot:
      word(std::to_string(depth_of(e->slot)) + " index"), pushed(1);
      return;
    case PsNode::kOp:
      for (const PsExpr& a : e->args) emit(a);
      word(e->op), pushed(1 - int(e->args.size()));
      return;
    case PsNode::kMax0:
      emit(e->args[0]);
      word("dup 0 lt { pop 0 } if"), pushed(2), pushed(-2);
      return;
    case PsNode::kPow:
      emit(e->args[0]);
      word(ps_number(e->value) + " exp"), pushed(1), pushed(-1);
      return;
    case PsNode::kNearRoot: {
      emit(e->args[0]);                           // disc
      word("dup 0 lt {"), pushed(2), pushed(-2);  // ifelse takes the test before either branch runs
      word("pop"), pushed(-1);
      emit(e->args[1]);
      word("} { sqrt");  // the second branch starts as the first did: disc on top
      emit(e->args[1]);
      word("add"), pushed(-1);
      emit(e->args[2]);
      word("exch div } ifelse"), pushed(-1);
      return;
    }
  }
}

PsExpr PsStack::keep(const PsExpr& e) {
  if (e->kind == PsNode::kConst || e->kind == PsNode::kSlot) return e;
  emit(e);
  if (extra_ != 1) throw std::logic_error("ps_stack: an expression left other than one value");
  extra_ = 0;
  slots_.push_back(next_slot_);
  PsNode n;
  n.kind = PsNode::kSlot, n.slot = next_slot_++;
  return make(std::move(n));
}

void PsStack::retain(const std::vector<PsExpr>& live) {
  std::vector<int> keep;
  for (const PsExpr& e : live)
    if (e->kind == PsNode::kSlot) keep.push_back(e->slot);
  for (size_t i = slots_.size(); i-- > 0;) {
    if (std::find(keep.begin(), keep.end(), slots_[i]) != keep.end()) continue;
    const size_t d = slots_.size() - 1 - i;  // depth from the top
    word(d == 0 ? std::string("pop") : std::to_string(d + 1) + " -1 roll pop");
    slots_.erase(slots_.begin() + long(i));
  }
}

void PsStack::finish(const std::vector<PsExpr>& outputs) {
  std::vector<PsExpr> out;
  for (const PsExpr& e : outputs) {
    emit(e);  // a fresh copy on top, in order, even of a slot or a constant
    extra_ = 0;
    slots_.push_back(next_slot_);
    PsNode n;
    n.kind = PsNode::kSlot, n.slot = next_slot_++;
    out.push_back(make(std::move(n)));
  }
  retain(out);
}

}  // namespace catoptric::drivers
