// `candide model`: what a model file holds (counts and unit names), as text or JSON.
#include <iostream>
#include <nlohmann/json.hpp>

#include "cli/commands.h"
#include "candide/io/wfm_reader.h"

namespace candide::cli {

namespace {
nlohmann::json units_json(const std::vector<DeformationUnit>& units) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& u : units) {
    nlohmann::json j = {{"name", u.name}, {"label", u.label}, {"vertices", u.vertices.size()}};
    if (!u.code.empty()) j["code"] = u.code;
    if (!u.mpeg4_unit.empty()) j["mpeg4_unit"] = u.mpeg4_unit;
    a.push_back(j);
  }
  return a;
}
}  // namespace

Runner add_model_command(CLI::App& app) {
  struct Options { std::string model; bool json = false; };
  auto opt = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("model", "Print what a Candide model file holds: counts and unit names.");
  cmd->add_option("--model", opt->model, "Candide-3 .wfm file (default: $CANDIDE_MODEL or assets/candide3.wfm)");
  cmd->add_flag("--json", opt->json, "Print JSON instead of text");
  return [opt]() {
    const std::string path = resolve_model_path(opt->model);
    Model m = read_model_file(path);
    if (opt->json) {
      nlohmann::json j = {{"file", path},
                          {"vertices", m.vertex_count()},
                          {"triangles", m.triangles.size()},
                          {"animation_units", m.animation_units.size()},
                          {"shape_units", m.shape_units.size()},
                          {"unused_vertices", m.unused_vertices()},
                          {"animation_unit_list", units_json(m.animation_units)},
                          {"shape_unit_list", units_json(m.shape_units)}};
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << path << "\n"
              << "  vertices:        " << m.vertex_count() << "\n"
              << "  triangles:       " << m.triangles.size() << "\n"
              << "  animation units: " << m.animation_units.size() << "\n"
              << "  shape units:     " << m.shape_units.size() << "\n\nAnimation units:\n";
    for (const auto& u : m.animation_units)
      std::cout << "  " << (u.code.empty() ? "" : u.code + "  ") << u.name << "  (" << u.vertices.size() << " vertices)\n";
    std::cout << "\nShape units:\n";
    for (const auto& u : m.shape_units) std::cout << "  " << u.name << "  (" << u.vertices.size() << " vertices)\n";
    return 0;
  };
}

}  // namespace candide::cli
