#include "PacsTypes.h"

#include <algorithm>
#include <cctype>

namespace fivrs::pacs {

std::string aeTitleProblem(const std::string& title) {
  if (title.empty()) return "an AE title cannot be empty";
  if (title.size() > 16) return "AE title '" + title + "' is longer than 16 characters";
  if (std::all_of(title.begin(), title.end(), [](char c) { return c == ' '; }))
    return "an AE title cannot be only spaces";
  for (char c : title)
    if (c == '\\' || static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) > 0x7e)
      return "AE title '" + title + "' holds a backslash or a character outside plain ASCII";
  return {};
}

bool parsePacsServer(const std::string& text, PacsServer* server, std::string* error) {
  const auto fail = [&](const std::string& why) {
    *error = "server '" + text + "': " + why + " (expected AET@HOST:PORT, for example ORTHANC@127.0.0.1:4242)";
    return false;
  };
  const auto at = text.find('@');
  const auto colon = text.rfind(':');
  if (at == std::string::npos || colon == std::string::npos || colon < at) return fail("not AET@HOST:PORT");
  PacsServer s;
  s.aeTitle = text.substr(0, at);
  s.host = text.substr(at + 1, colon - at - 1);
  const std::string port = text.substr(colon + 1);
  if (const std::string why = aeTitleProblem(s.aeTitle); !why.empty()) return fail(why);
  if (s.host.empty()) return fail("no host");
  if (port.empty() || port.size() > 5 || !std::all_of(port.begin(), port.end(), ::isdigit)) return fail("the port is not a number");
  const long p = std::stol(port);
  if (p < 1 || p > 65535) return fail("the port is outside 1-65535");
  s.port = static_cast<uint16_t>(p);
  *server = s;
  return true;
}

const char* levelName(QueryLevel level) {
  switch (level) {
    case QueryLevel::Patient: return "patient";
    case QueryLevel::Study: return "study";
    case QueryLevel::Series: return "series";
  }
  return "study";
}

bool parseLevel(const std::string& text, QueryLevel* level) {
  for (QueryLevel l : {QueryLevel::Patient, QueryLevel::Study, QueryLevel::Series})
    if (text == levelName(l)) {
      *level = l;
      return true;
    }
  return false;
}

}  // namespace fivrs::pacs
