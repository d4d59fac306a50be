// tillage_implement_gen: writes the URDF and STL meshes of implements and the tractor from their
// parameter YAMLs. `make descriptions` regenerates everything committed under urdf/. Options:
// tillage_implement_gen --help (docs/cli.md).
#include <iostream>
#include <string>
#include <vector>

#include "implements/description.h"
#include "tools/cli.h"

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string out = "urdf";
  tillage::tools::Cli cli("tillage_implement_gen",
                          "Writes DIR/<name>.urdf and DIR/meshes/<name>/*.stl for each implement or tractor parameter file.");
  cli.app().add_option("params", inputs, "parameter YAMLs (config/implements/*.yaml, config/machine/tractor.yaml)")->required();
  cli.app().add_option("--out", out, "output folder");
  std::vector<std::string> sets;
  bool print_resolved = false;
  cli.app().add_option("--set", sets, "KEY=VALUE: sets a dotted parameter over the file (repeatable; one params file only)");
  cli.app().add_flag("--print-resolved", print_resolved,
                     "print the parameters the generator would read (--set applied) as YAML, write nothing, and exit");
  if (const auto code = cli.parse(argc, argv)) return *code;
  if (!sets.empty() && inputs.size() != 1) return cli.usage_error("--set: give one parameter file, not " + std::to_string(inputs.size()));
  if (print_resolved && inputs.size() != 1) return cli.usage_error("--print-resolved: give one parameter file");
  return cli.run([&]() {
    std::vector<tillage::config::Override> overrides;
    for (const auto& s : sets) overrides.push_back(tillage::config::parse_override(s));
    // Generate everything before writing anything: one bad file leaves all outputs untouched.
    std::vector<tillage::implements::Description> all;
    for (const auto& in : inputs) all.push_back(tillage::implements::generate_description(in, overrides));
    if (print_resolved) {
      YAML::Emitter e;
      e << tillage::implements::resolve_parameters(inputs[0], overrides);
      std::cout << e.c_str() << "\n";
      return 0;
    }
    for (const auto& d : all) {
      tillage::implements::write_description(d, out);
      size_t triangles = 0;
      for (const auto& m : d.meshes) triangles += m.mesh.size();
      std::cout << out << "/" << d.robot.name << ".urdf: " << d.robot.links.size() << " links, " << d.robot.joints.size()
                << " joints, " << d.meshes.size() << " meshes, " << triangles << " triangles\n";
    }
    return 0;
  });
}
