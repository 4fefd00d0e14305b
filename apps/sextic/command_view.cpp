#include <iostream>
#include <memory>

#include "commands.hpp"
#include "output_files.hpp"
#include "view_page.hpp"

namespace sextic::cli {

CommandRunner add_view_command(CLI::App& app) {
  auto dir = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "view", "Write DIR/view.html, the interactive 3D replay, for a 'sextic plan --out DIR' result");
  sub->add_option("dir", *dir, "A plan's output folder (holding result.json)")->required();
  return [dir]() {
    const std::filesystem::path folder(*dir);
    const std::filesystem::path result_path = folder / "result.json";
    const nlohmann::json result = read_result(result_path);
    const TrajectoryProblem problem(scenario_of_result(result, result_path));
    nlohmann::json data;
    try {
      data = view_data(problem, result);
    } catch (const InputError& e) {
      throw InputError({result_path.string(), 0, 0}, e.field(), e.message());
    }
    OutputSet files(folder);
    files.add("view.html", view_html(data));
    files.commit();
    std::cout << "wrote " << (folder / "view.html").string() << "\n";
    return 0;
  };
}

}  // namespace sextic::cli
