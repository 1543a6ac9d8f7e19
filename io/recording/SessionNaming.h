#pragma once
// Session ids and the never-overwrite rule: a session id is taken only when no file of that
// session exists in the folder yet.
#include <string>

namespace fivrs::recording {

// UTC start time, "20240501-120000": sorts by time, carries nothing about the participant.
std::string defaultSessionId();
// Keeps [A-Za-z0-9._-], replaces anything else with '-' (the id becomes part of file names).
std::string sanitizeSessionId(const std::string& id);
// `wanted`, or "wanted-2", "wanted-3"... the first with no "<id>_*.h5" in `folder`.
std::string unusedSessionId(const std::string& folder, const std::string& wanted);

}  // namespace fivrs::recording
