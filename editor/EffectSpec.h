#pragma once
// Effects spelled as text, as `fivrs-cli edit --op` takes them (INTERFACES.md):
//   threshold:LO:HI  islands:keep-largest  islands:min-mm3:V  margin:MM  smooth:median|opening|closing:MM
//   logical:add|subtract|intersect:OTHER  fill-between-slices
// Kept beside the effects so a script console or a macro recorder can use the same spelling.
#include <memory>
#include <string>

#include "Effect.h"

namespace fivrs::editor {

// The effect, or null with *error saying what is wrong with `spec` and what is accepted.
std::shared_ptr<const Effect> parseEffectSpec(const std::string& spec, std::string* error);

// One line per accepted spelling, for usage texts.
const char* effectSpecHelp();

}  // namespace fivrs::editor
