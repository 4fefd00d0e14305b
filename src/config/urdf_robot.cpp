// Reading a serial chain from URDF with urdfdom.

#include "sextic/config/urdf.hpp"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <stdexcept>

#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include "config/input_file.hpp"
#include "sextic/support/input_limits.hpp"

namespace sextic {
namespace {

constexpr double kMetre = 1000.0;  // URDF lengths are in metres, Sextic's in mm

Rigid to_rigid(const urdf::Pose& pose) {
  Rigid r;
  const urdf::Rotation& q = pose.rotation;
  r.rotation = Eigen::Quaterniond(q.w, q.x, q.y, q.z).normalized().toRotationMatrix();
  r.translation = Vec3(pose.position.x, pose.position.y, pose.position.z) * kMetre;
  return r;
}

// urdfdom says why a file is not a URDF through console_bridge, on the console, in lines of its own
// before Sextic's message: collected instead, and the first error put into that message.
class CollectedLog final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR && first_error.empty()) first_error = text;
  }
  std::string first_error;
};

urdf::ModelInterfaceSharedPtr parse_quietly(const std::string& text, std::string& error) {
  static std::mutex mutex;  // the output handler is global
  const std::lock_guard<std::mutex> guard(mutex);
  CollectedLog log;
  console_bridge::useOutputHandler(&log);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (...) {
    console_bridge::restorePreviousOutputHandler();
    throw;
  }
  console_bridge::restorePreviousOutputHandler();
  error = log.first_error;
  return model;
}

// The 1-based line of the first "<!DOCTYPE" (any case), or 0.
int doctype_line(const std::string& text) {
  std::string lower(text.size(), ' ');
  std::transform(text.begin(), text.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  const auto at = lower.find("<!doctype");
  if (at == std::string::npos) return 0;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
}

// A link that is the child of two joints closes a loop: the chain to the tip would depend on which
// joint urdfdom kept. Refused, naming both joints.
std::invalid_argument two_parents(const std::string& file, const std::string& link, const std::string& first,
                                  const std::string& second) {
  return std::invalid_argument("URDF '" + file + "': link '" + link + "' is the child of two joints ('" + first +
                               "' and '" + second + "'): a closed loop, which a serial chain cannot have");
}

// The joint graph, read from the XML before urdfdom builds its tree: a joint that joins a link to
// itself, a link that is the child of two joints, or a cycle of links closes a loop, which a serial
// chain cannot have (and urdfdom's tree of shared pointers would then never be freed: found by
// fuzz_urdf). Read with TinyXML 1 exactly as urdfdom reads it (the same library, the text up to its
// first NUL): a stricter reader (tinyxml2 refuses unquoted attributes and "--" in comments) let
// such a file through to urdfdom unchecked, and the walk from the tip then never ended (fuzz_urdf
// again). Text that is not XML is left to urdfdom's own message.
void check_joint_graph(const std::string& text, const std::string& file) {
  TiXmlDocument doc;
  doc.Parse(text.c_str());
  if (doc.Error()) return;
  const TiXmlElement* robot = doc.FirstChildElement("robot");
  if (!robot) return;
  const auto link_of = [](const TiXmlElement* joint, const char* which) -> std::string {
    const TiXmlElement* e = joint->FirstChildElement(which);
    const char* name = e ? e->Attribute("link") : nullptr;
    return name ? name : "";
  };
  std::map<std::string, std::pair<std::string, std::string>> parent;  // child link -> (joint, parent link)
  for (const TiXmlElement* j = robot->FirstChildElement("joint"); j; j = j->NextSiblingElement("joint")) {
    const std::string name = j->Attribute("name") ? j->Attribute("name") : "";
    const std::string from = link_of(j, "parent"), to = link_of(j, "child");
    if (from.empty() || to.empty()) continue;  // urdfdom says what is missing
    if (from == to)
      throw std::invalid_argument("URDF '" + file + "': joint '" + name + "' joins link '" + to +
                                  "' to itself: a closed loop, which a serial chain cannot have");
    const auto [it, inserted] = parent.emplace(to, std::make_pair(name, from));
    if (!inserted) throw two_parents(file, to, it->second.first, name);
  }
  // Each link has one parent at most: a loop is a walk up the parents that comes back. A walk
  // stops at a link already known to reach a root, so the whole check is linear.
  std::set<std::string> rooted;
  for (const auto& start : parent) {
    std::set<std::string> path{start.first};
    std::string joints = "'" + start.second.first + "'";
    std::string link = start.second.second;
    for (auto up = parent.find(link); up != parent.end() && !rooted.count(link); up = parent.find(link)) {
      joints += ", '" + up->second.first + "'";
      if (!path.insert(link).second)
        throw std::invalid_argument("URDF '" + file + "': the joints " + joints + " form a closed loop of links ('" +
                                    link + "' is its own ancestor), which a serial chain cannot have");
      link = up->second.second;
    }
    rooted.insert(path.begin(), path.end());
  }
}

}  // namespace

UrdfRobot load_urdf_model(const std::filesystem::path& file, const std::string& base_link,
                          const std::string& tip_link) {
  // Checked like a config file (regular, at most 16 MB, UTF-8): /dev/zero is an error, not a hang.
  std::string text;
  try {
    text = detail::read_input_file(file, "URDF file");
  } catch (const InputError& e) {
    throw std::invalid_argument(e.what());
  }
  // A DTD could declare entities; none is read, but the file is refused with the reason rather than
  // with urdfdom's "no robot element".
  if (const int line = doctype_line(text))
    throw std::invalid_argument("URDF '" + file.string() + "' line " + std::to_string(line) +
                                ": a <!DOCTYPE> declaration is refused (no DTD or entity is read from a URDF); "
                                "remove it");
  check_joint_graph(text, file.string());
  std::string parse_error;
  const urdf::ModelInterfaceSharedPtr model = parse_quietly(text, parse_error);
  if (!model)
    throw std::invalid_argument("'" + file.string() + "' is not a valid URDF file" +
                                (parse_error.empty() ? std::string() : " (urdfdom: " + parse_error + ")"));
  // Again on urdfdom's model, and the walk below refuses a link it meets twice: check_joint_graph
  // reads the same text with the same reader, and these keep a loop from hanging the walk if the
  // two ever parted.
  std::map<std::string, std::string> parent_joint;
  for (const auto& [name, joint] : model->joints_) {
    if (joint->parent_link_name == joint->child_link_name)
      throw std::invalid_argument("URDF '" + file.string() + "': joint '" + name + "' has link '" +
                                  joint->child_link_name +
                                  "' as its own parent: a closed loop, which a serial chain cannot have");
    const auto [it, inserted] = parent_joint.emplace(joint->child_link_name, name);
    if (!inserted) throw two_parents(file.string(), joint->child_link_name, it->second, name);
  }
  if (!model->getLink(base_link))
    throw std::invalid_argument("URDF '" + file.string() + "' has no link '" + base_link + "'");
  if (!model->getLink(tip_link))
    throw std::invalid_argument("URDF '" + file.string() + "' has no link '" + tip_link + "'");
  // From the tip up to the base, then reversed.
  std::vector<ChainJoint> joints;
  std::string link = tip_link;
  std::set<std::string> walked;
  while (link != base_link) {
    if (!walked.insert(link).second)
      throw std::invalid_argument("URDF '" + file.string() + "': link '" + link +
                                  "' is its own ancestor: a closed loop, which a serial chain cannot have");
    const urdf::LinkConstSharedPtr l = model->getLink(link);
    const urdf::JointConstSharedPtr j = l->parent_joint;
    if (!j)
      throw std::invalid_argument("URDF '" + file.string() + "': link '" + base_link + "' is not an ancestor of '" +
                                  tip_link + "'");
    ChainJoint joint;
    joint.name = j->name;
    joint.child = link;
    joint.origin = to_rigid(j->parent_to_joint_origin_transform);
    if (!(joint.origin.translation.cwiseAbs().maxCoeff() <= kWorkspaceMm) || !joint.origin.rotation.allFinite())
      throw std::invalid_argument("URDF '" + file.string() + "': joint '" + j->name +
                                  "' has an origin outside the workspace (|x| <= 1e6 mm) or not finite");
    joint.axis = Vec3(j->axis.x, j->axis.y, j->axis.z);
    switch (j->type) {
      case urdf::Joint::REVOLUTE: joint.type = JointType::revolute; break;
      case urdf::Joint::CONTINUOUS: joint.type = JointType::continuous; break;
      case urdf::Joint::FIXED: joint.type = JointType::fixed; break;
      default:
        throw std::invalid_argument("URDF '" + file.string() + "': joint '" + j->name +
                                    "' is not revolute, continuous or fixed (only those are supported)");
    }
    // A moving joint that mimics another is not a decision variable of its own; Sextic would make it
    // one. Refused (a fixed joint carrying <mimic>, as the Panda's fingers in some models, moves nothing).
    if (j->mimic && joint.type != JointType::fixed)
      throw std::invalid_argument("URDF '" + file.string() + "': joint '" + j->name + "' mimics joint '" +
                                  j->mimic->joint_name +
                                  "': mimic joints are not supported on the planned chain (make it fixed or "
                                  "remove <mimic>)");
    if (j->limits && joint.type == JointType::revolute) {
      if (!(j->limits->lower < j->limits->upper))
        throw std::invalid_argument("URDF '" + file.string() + "': joint '" + j->name + "' has lower limit >= upper");
      joint.limit = JointLimit{j->limits->lower, j->limits->upper};
    }
    if (j->limits && joint.type != JointType::fixed && j->limits->velocity > 0.0)
      joint.velocity_limit = j->limits->velocity;
    joints.push_back(std::move(joint));
    link = j->parent_link_name;
  }
  std::reverse(joints.begin(), joints.end());
  const auto moving =
      std::count_if(joints.begin(), joints.end(), [](const ChainJoint& j) { return j.type != JointType::fixed; });
  if (moving == 0)
    throw std::invalid_argument("URDF '" + file.string() + "': no moving joint between '" + base_link + "' and '" +
                                tip_link + "'");
  if (static_cast<std::size_t>(moving) > kMaxJoints)
    throw std::invalid_argument("URDF '" + file.string() + "': at most " + std::to_string(kMaxJoints) +
                                " moving joints are supported");
  UrdfRobot out{model->getName(), Robot(std::move(joints), Rigid{}, base_link), {}, {}, {}};
  std::set<std::string> on_chain;
  for (const Robot::LinkPlacement& placement : out.robot.links()) on_chain.insert(placement.name);
  // The links rigidly attached to each link of the chain: itself, then, depth first, the links
  // hanging from it by fixed joints off the chain (a hand and its fingers beyond the tip), with
  // their poses in its frame.
  struct Attached {
    urdf::LinkConstSharedPtr link;
    Rigid pose;
  };
  auto attached_to = [&](const urdf::LinkConstSharedPtr& root) {
    std::vector<Attached> out_links{{root, Rigid{}}};
    for (std::size_t i = 0; i < out_links.size(); ++i) {
      const Attached a = out_links[i];
      for (const urdf::JointSharedPtr& j : a.link->child_joints) {
        if (!j || j->type != urdf::Joint::FIXED || on_chain.count(j->child_link_name)) continue;
        const urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
        if (!child) continue;
        const Rigid origin = to_rigid(j->parent_to_joint_origin_transform);
        if (!(origin.translation.cwiseAbs().maxCoeff() <= kWorkspaceMm) || !origin.rotation.allFinite())
          throw std::invalid_argument("URDF '" + file.string() + "': joint '" + j->name +
                                      "' has an origin outside the workspace (|x| <= 1e6 mm) or not finite");
        out_links.push_back({child, a.pose * origin});
      }
    }
    return out_links;
  };
  // The collision geometry of every link on the chain and of the links fixed to it, in the
  // links' order; each shape belongs to the chain's link.
  for (const Robot::LinkPlacement& placement : out.robot.links()) {
    const urdf::LinkConstSharedPtr chain_link = model->getLink(placement.name);
    if (!chain_link) continue;
    for (const Attached& attached : attached_to(chain_link)) {
      const urdf::LinkConstSharedPtr& l = attached.link;
      out.rigid_links.emplace_back(l->name, placement.name);
      for (const urdf::CollisionSharedPtr& c : l->collision_array) {
        if (!c || !c->geometry) continue;
        const Rigid pose = attached.pose * to_rigid(c->origin);
        const std::string where = "URDF '" + file.string() + "': link '" + l->name + "'";
        auto length = [&](double metres, const char* what) {
          const double mm = metres * kMetre;
          if (!(mm >= 0.0 && mm <= kWorkspaceMm))
            throw std::invalid_argument(where + " has a collision " + what + " outside [0, 1e6] mm");
          return mm;
        };
        if (!(pose.translation.cwiseAbs().maxCoeff() <= kWorkspaceMm))
          throw std::invalid_argument(where + " has a collision origin outside the workspace (|x| <= 1e6 mm)");
        switch (c->geometry->type) {
          case urdf::Geometry::CYLINDER: {
            const auto& g = static_cast<const urdf::Cylinder&>(*c->geometry);
            const double half = 0.5 * length(g.length, "cylinder length");
            out.shapes.push_back({placement.name, pose * Vec3(0, 0, -half), pose * Vec3(0, 0, half),
                                  length(g.radius, "cylinder radius")});
            break;
          }
          case urdf::Geometry::SPHERE: {
            const auto& g = static_cast<const urdf::Sphere&>(*c->geometry);
            out.shapes.push_back(
                {placement.name, pose.translation, pose.translation, length(g.radius, "sphere radius")});
            break;
          }
          case urdf::Geometry::BOX: {
            const auto& g = static_cast<const urdf::Box&>(*c->geometry);
            out.shapes.push_back(box_capsule(
                placement.name, pose,
                Vec3(length(g.dim.x, "box size"), length(g.dim.y, "box size"), length(g.dim.z, "box size"))));
            break;
          }
          default:
            if (std::find(out.mesh_links.begin(), out.mesh_links.end(), placement.name) == out.mesh_links.end())
              out.mesh_links.push_back(placement.name);
        }
      }
    }
  }
  return out;
}

Robot load_urdf(const std::filesystem::path& file, const std::string& base_link, const std::string& tip_link) {
  return load_urdf_model(file, base_link, tip_link).robot;
}

}  // namespace sextic
