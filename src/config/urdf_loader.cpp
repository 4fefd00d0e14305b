#include "sextic/config/urdf.hpp"

namespace sextic {
namespace {
UrdfLoader& loader() {
  static UrdfLoader instance;
  return instance;
}
}  // namespace

const UrdfLoader& urdf_loader() { return loader(); }
void set_urdf_loader(UrdfLoader l) { loader() = std::move(l); }

}  // namespace sextic
