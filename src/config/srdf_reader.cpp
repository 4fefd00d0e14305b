// Reading an SRDF's group chains and disabled collision pairs with tinyxml2.

#include <stdexcept>

#include <tinyxml2.h>

#include "config/input_file.hpp"
#include "sextic/config/motionbenchmaker.hpp"

namespace sextic {

Srdf load_srdf(const std::filesystem::path& file) {
  std::string text;
  try {
    text = detail::read_input_file(file, "SRDF file");
  } catch (const InputError& e) {
    throw std::invalid_argument(e.what());
  }
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw std::invalid_argument("SRDF '" + file.string() + "' line " + std::to_string(doc.ErrorLineNum()) + ": " +
                                doc.ErrorStr());
  const tinyxml2::XMLElement* robot = doc.FirstChildElement("robot");
  if (!robot) throw std::invalid_argument("SRDF '" + file.string() + "' has no <robot> element");
  auto attribute = [&](const tinyxml2::XMLElement* e, const char* name) {
    const char* value = e->Attribute(name);
    if (!value || !*value)
      throw std::invalid_argument("SRDF '" + file.string() + "' line " + std::to_string(e->GetLineNum()) + ": <" +
                                  e->Name() + "> has no " + name);
    return std::string(value);
  };
  Srdf srdf;
  for (const tinyxml2::XMLElement* g = robot->FirstChildElement("group"); g; g = g->NextSiblingElement("group"))
    for (const tinyxml2::XMLElement* c = g->FirstChildElement("chain"); c; c = c->NextSiblingElement("chain"))
      srdf.chains.push_back({attribute(g, "name"), attribute(c, "base_link"), attribute(c, "tip_link")});
  for (const tinyxml2::XMLElement* d = robot->FirstChildElement("disable_collisions"); d;
       d = d->NextSiblingElement("disable_collisions"))
    srdf.disabled.emplace_back(attribute(d, "link1"), attribute(d, "link2"));
  return srdf;
}

}  // namespace sextic
