// MoveIt .scene import: both layouts of the format, poses composed by hand, errors at file:line.
#include <catch2/catch.hpp>

#include <numbers>

#include "sextic/config/moveit_scene.hpp"
#include "sextic/problem/scenario.hpp"
#include "sextic/support/error.hpp"

using namespace sextic;

TEST_CASE("moveit scene: shapes without object poses (MoveIt before 1.1), colours optional") {
  const auto obstacles = parse_moveit_scene(R"(my scene
* crate
2
box
0.2 0.4 0.6
1 0 0.5
0 0 0 1
0 0 1 1
sphere
0.1
0 1 0
0 0 0 1
* pipe
1
cylinder
0.05 0.8
0 0 1
0 0.7071067811865476 0 0.7071067811865476
.
)",
                                            "a.scene");
  REQUIRE(obstacles.size() == 3);
  const Box& box = std::get<Box>(obstacles[0]);
  CHECK(box.size.isApprox(Vec3(200, 400, 600)));
  CHECK(box.center.isApprox(Vec3(1000, 0, 500)));
  const Sphere& sphere = std::get<Sphere>(obstacles[1]);
  CHECK(sphere.radius == Approx(100));
  CHECK(sphere.center.isApprox(Vec3(0, 1000, 0)));
  const Cylinder& pipe = std::get<Cylinder>(obstacles[2]);
  CHECK(pipe.radius == Approx(50));
  CHECK(pipe.length == Approx(800));
  // 90 degrees about y: the cylinder's axis (local z) lies along x.
  CHECK((pipe.rotation * Vec3::UnitZ()).isApprox(Vec3::UnitX()));
}

TEST_CASE("moveit scene: an object pose (MoveIt 1.1 and later) carries its shapes") {
  // The object sits at (1, 0, 0) turned 90 degrees about z; its box 0.5 m along its own x ends up
  // at (1, 0.5, 0) with its x side along the base's y.
  const auto obstacles = parse_moveit_scene(R"(posed
* thing
1 0 0
0 0 0.7071067811865476 0.7071067811865476
1
box
0.1 0.2 0.3
0.5 0 0
0 0 0 1
0 0 0 0
.
)",
                                            "b.scene");
  REQUIRE(obstacles.size() == 1);
  const Box& box = std::get<Box>(obstacles[0]);
  CHECK(box.center.isApprox(Vec3(1000, 500, 0)));
  CHECK((box.rotation * Vec3::UnitX()).isApprox(Vec3::UnitY()));
}

TEST_CASE("moveit scene: unsupported or broken content is an input error at its line") {
  CHECK_THROWS_WITH(
      parse_moveit_scene("s\n* cone1\n1\ncone\n0.1 0.2\n0 0 0\n0 0 0 1\n.\n", "c.scene"),
      Catch::Contains("c.scene:4:1: object 'cone1'.shape[0]: shape 'cone' of object 'cone1' is not supported"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* b\n1\nbox\n0.1 0.2\n0 0 0\n0 0 0 1\n.\n", "d.scene"),
                    Catch::Contains("d.scene:5:1: object 'b'.shape[0].dimensions: expected 3 numbers, got 2"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* b\n1\nbox\n0.1 x 0.2\n", "e.scene"),
                    Catch::Contains("e.scene:5:1: object 'b'.shape[0].dimensions: 'x' is not a number"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* b\n1\nbox\n0.1 0.1 0.1\n0 0 0\n", "f.scene"),
                    Catch::Contains("f.scene:7:1: object 'b'.shape[0].orientation: the file ends here"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\nbox\n", "g.scene"),
                    Catch::Contains("g.scene:2:1: object: expected '* name' or '.'"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* b\n1\nbox\n0 0.1 0.1\n0 0 0\n0 0 0 1\n.\n", "h.scene"),
                    Catch::Contains("dimensions must be positive"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* b\n1e20\nbox\n", "i.scene"),
                    Catch::Contains("i.scene:3:1: object 'b'.shapes: more than 1,000,000 shapes in one object"));
}

TEST_CASE("moveit scene: the shipped scenes load, the shelf has 10 boxes") {
  const std::string dir = std::string(SEXTIC_SOURCE_DIR) + "/configs/scenes/";
  CHECK(load_moveit_scene(dir + "shelf.scene").size() == 10);
  CHECK(load_moveit_scene(dir + "table.scene").size() == 5);
  CHECK(load_moveit_scene(dir + "bookshelf.scene").size() == 11);
  CHECK(load_moveit_scene(dir + "bin.scene").size() == 5);
  CHECK(load_moveit_scene(dir + "cage.scene").size() == 8);
  // The shelf's left wall: 0.35 x 0.02 x 1.2 m centred at (0.675, -0.4, 0.4) m.
  const auto shelf = load_moveit_scene(dir + "shelf.scene");
  const Box& left = std::get<Box>(shelf[0]);
  CHECK(left.size.isApprox(Vec3(350, 20, 1200)));
  CHECK(left.center.isApprox(Vec3(675, -400, 400)));
}

TEST_CASE("moveit scene: anything after the final '.' is an error at its line, not dropped objects") {
  // A '.' after each object: the second object would have been lost, and with it its collisions.
  const std::string two = "s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n.\n* b\n1\nsphere\n0.1\n1 0 0\n0 0 0 1\n.\n";
  CHECK_THROWS_WITH(parse_moveit_scene(two, "dots.scene"),
                    Catch::Contains("dots.scene:9:1: end: the scene ended with '.' on an earlier line") &&
                        Catch::Contains("one '.', after the last object"));
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n.\n\n  garbage here !!!\n", "g.scene"),
                    Catch::Contains("g.scene:10:3: end:"));
  // Blank lines after it are fine, and the same objects without the inner '.' load, both of them.
  CHECK(parse_moveit_scene("s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n.\n\n \n", "ok.scene").size() == 1);
  const std::string fixed = "s\n* a\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n* b\n1\nsphere\n0.1\n1 0 0\n0 0 0 1\n.\n";
  CHECK(parse_moveit_scene(fixed, "fixed.scene").size() == 2);
}

TEST_CASE("moveit scene: fewer shapes than the object's count is reported as the count, at its line") {
  CHECK_THROWS_WITH(parse_moveit_scene("s\n* a\n2\nsphere\n0.1\n0 0 0\n0 0 0 1\n.\n", "few.scene"),
                    Catch::Contains("few.scene:8:1: object 'a'.shapes: object 'a' says it has 2 shapes, but the "
                                    "scene ends after 1"));
  CHECK_THROWS_WITH(
      parse_moveit_scene("s\n* a\n3\nsphere\n0.1\n0 0 0\n0 0 0 1\n* b\n1\nsphere\n0.1\n0 0 0\n0 0 0 1\n.\n", "f2.scene"),
      Catch::Contains("f2.scene:8:1: object 'a'.shapes: object 'a' says it has 3 shapes, but the next object begins "
                      "after 1"));
}
