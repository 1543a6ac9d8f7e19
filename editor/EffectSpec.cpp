#include "EffectSpec.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <vector>

#include "FillBetweenSlicesEffect.h"
#include "IslandsEffect.h"
#include "LogicalEffect.h"
#include "MarginEffect.h"
#include "SmoothingEffect.h"
#include "ThresholdEffect.h"

namespace fivrs::editor {

namespace {

std::vector<std::string> splitColons(const std::string& s, std::size_t maxParts) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (parts.size() + 1 < maxParts) {
    const std::size_t colon = s.find(':', start);
    if (colon == std::string::npos) break;
    parts.push_back(s.substr(start, colon - start));
    start = colon + 1;
  }
  parts.push_back(s.substr(start));  // the last part keeps its colons (a segment name may have them)
  return parts;
}

// The whole text as a finite number, else false.
bool number(const std::string& text, double* value) {
  if (text.empty()) return false;
  char* end = nullptr;
  errno = 0;
  *value = std::strtod(text.c_str(), &end);
  return errno == 0 && end == text.c_str() + text.size() && std::isfinite(*value);
}

std::shared_ptr<const Effect> refuse(std::string* why, const std::string& message) {
  *why = message;
  return nullptr;
}

std::shared_ptr<const Effect> build(const std::vector<std::string>& p, std::string* why) {
  const std::string& op = p[0];
  double a = 0, b = 0;
  if (op == "threshold") {
    if (p.size() != 3) return refuse(why, "threshold takes threshold:LO:HI");
    if (!number(p[1], &a) || !number(p[2], &b))
      return refuse(why, "threshold bounds must be numbers (HU for CT), as in threshold:226:3071");
    return std::make_shared<ThresholdEffect>(a, b);
  }
  if (op == "islands") {
    if (p.size() == 2 && p[1] == "keep-largest") return std::make_shared<IslandsEffect>(IslandsMode::KeepLargest);
    if (p.size() == 3 && p[1] == "min-mm3") {
      if (!number(p[2], &a)) return refuse(why, "islands:min-mm3:V takes a volume in mm3, as in islands:min-mm3:100");
      return std::make_shared<IslandsEffect>(IslandsMode::RemoveSmaller, a);
    }
    return refuse(why, "islands takes islands:keep-largest or islands:min-mm3:V");
  }
  if (op == "margin") {
    if (p.size() != 2 || !number(p[1], &a))
      return refuse(why, "margin takes margin:MM, a distance in mm (negative shrinks), as in margin:-1.5");
    return std::make_shared<MarginEffect>(a);
  }
  if (op == "smooth") {
    if (p.size() != 3) return refuse(why, "smooth takes smooth:median|opening|closing:MM");
    const SmoothingMethod m = p[1] == "median" ? SmoothingMethod::Median
                              : p[1] == "opening" ? SmoothingMethod::Opening
                                                  : SmoothingMethod::Closing;
    if (p[1] != "median" && p[1] != "opening" && p[1] != "closing")
      return refuse(why, "smooth method '" + p[1] + "' is not median, opening or closing");
    if (!number(p[2], &a)) return refuse(why, "smooth:" + p[1] + ":MM takes a kernel size in mm, as in smooth:" + p[1] + ":3");
    return std::make_shared<SmoothingEffect>(m, a);
  }
  if (op == "logical") {
    if (p.size() != 3 || p[2].empty()) return refuse(why, "logical takes logical:add|subtract|intersect:OTHER");
    LogicalOperation o;
    if (p[1] == "add") o = LogicalOperation::Add;
    else if (p[1] == "subtract") o = LogicalOperation::Subtract;
    else if (p[1] == "intersect") o = LogicalOperation::Intersect;
    else return refuse(why, "logical operation '" + p[1] + "' is not add, subtract or intersect");
    return std::make_shared<LogicalEffect>(o, p[2]);
  }
  if (op == "fill-between-slices") {
    if (p.size() != 1) return refuse(why, "fill-between-slices takes no parameters");
    return std::make_shared<FillBetweenSlicesEffect>();
  }
  *why = "unknown effect '" + op + "'";
  return nullptr;
}

}  // namespace

std::shared_ptr<const Effect> parseEffectSpec(const std::string& spec, std::string* error) {
  // logical:OP:OTHER keeps colons in OTHER; every other spelling has at most three parts.
  const bool logical = spec.rfind("logical:", 0) == 0;
  const auto parts = splitColons(spec, logical ? 3 : 16);
  std::string why;
  std::shared_ptr<const Effect> effect;
  try {
    effect = build(parts, &why);
  } catch (const std::invalid_argument& e) {
    why = e.what();
  }
  if (!effect && error) *error = "bad --op '" + spec + "': " + why + "; accepted: " + effectSpecHelp();
  return effect;
}

const char* effectSpecHelp() {
  return "threshold:LO:HI, islands:keep-largest, islands:min-mm3:V, margin:MM, "
         "smooth:median|opening|closing:MM, logical:add|subtract|intersect:OTHER, fill-between-slices";
}

}  // namespace fivrs::editor
