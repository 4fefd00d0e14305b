#pragma once
// MotionBenchMaker problems (Chamzas et al., RA-L 2022) as Sextic scenarios: each problem is a
// moveit_msgs/PlanningScene (sceneNNNN.yaml: boxes, cylinders and spheres with quaternion poses, in
// metres, and an allowed-collision matrix) and a moveit_msgs/MotionPlanRequest (requestNNNN.yaml:
// the start and a joint-space goal, by joint name). See docs/motionbenchmaker.md.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace sextic {

struct MbmImportSettings {
  std::filesystem::path set_dir;  // one set's folder (e.g. box_panda): sceneNNNN.yaml, requestNNNN.yaml
  std::filesystem::path urdf;     // the robot the problems were made with
  std::filesystem::path srdf;     // optional: its groups and disabled self-collision pairs
  // The planned chain; empty: the SRDF's chain of the request's group_name.
  std::string base_link, tip_link;
  // rad/s^2 per moving joint of the chain (URDF has none); empty: the manufacturer's published
  // values when the URDF's robot is one the importer knows (the Panda), else an error.
  std::vector<double> acceleration;
  std::size_t control_points = 8;  // B-spline control points per joint
  std::filesystem::path out;       // where the scenarios will be written (their paths are relative to it)
};

struct MbmScenario {
  std::string name;   // <set folder>-<NNNN>
  std::string yaml;   // the scenario; its scene is `<name>.scene` beside it
  std::string scene;  // MoveIt .scene text of the problem's objects
};

// A problem left out: its start or goal is in collision or outside the URDF's joint limits.
struct MbmInvalid {
  std::string problem;  // <set folder>-<NNNN>
  std::string reason;
};

struct MbmImport {
  std::vector<MbmScenario> valid;
  std::vector<MbmInvalid> invalid;
  std::string robot;  // the URDF's robot name
  std::string base_link, tip_link;
};

// Reads every problem of the set, in number order. Throws InputError naming the file, line and
// field on anything it cannot read (a mesh primitive, a joint the chain lacks, a malformed file),
// and std::invalid_argument for settings that do not fit the robot.
MbmImport import_motionbenchmaker(const MbmImportSettings& settings);

// The SRDF facts the importer uses: the chain of each group, and the disabled self-collision pairs.
struct Srdf {
  struct Chain {
    std::string group, base_link, tip_link;
  };
  std::vector<Chain> chains;
  std::vector<std::pair<std::string, std::string>> disabled;
};
// The SRDF reader (tinyxml2, in sextic_urdf; register_backends() installs it); unset without URDF
// support.
using SrdfReader = Srdf (*)(const std::filesystem::path& file);
SrdfReader srdf_reader();
void set_srdf_reader(SrdfReader reader);
Srdf load_srdf(const std::filesystem::path& file);

}  // namespace sextic
