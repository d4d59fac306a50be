// tillage_implement_gen: writes the URDF and STL meshes of implements and the tractor from their
// parameter YAMLs. `make descriptions` regenerates everything committed under urdf/.
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "implements/description.h"

int main(int argc, char** argv) {
  std::vector<std::string> inputs;
  std::string out = "urdf";
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--out" && i + 1 < argc) out = argv[++i];
    else if (a == "-h" || a == "--help") {
      std::cout << "usage: tillage_implement_gen PARAMS.yaml... [--out DIR]\n"
                   "  writes DIR/<name>.urdf and DIR/meshes/<name>/*.stl for each parameter file (default DIR: urdf)\n";
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "tillage_implement_gen: unknown option '" << a << "'\n";
      return 2;
    } else inputs.push_back(a);
  }
  if (inputs.empty()) {
    std::cerr << "tillage_implement_gen: no parameter file given (try --help)\n";
    return 2;
  }
  try {
    // Generate everything before writing anything: one bad file leaves all outputs untouched.
    std::vector<tillage::implements::Description> all;
    for (const auto& in : inputs) all.push_back(tillage::implements::generate_description(in));
    for (const auto& d : all) {
      tillage::implements::write_description(d, out);
      size_t triangles = 0;
      for (const auto& m : d.meshes) triangles += m.mesh.size();
      std::cout << out << "/" << d.robot.name << ".urdf: " << d.robot.links.size() << " links, " << d.robot.joints.size()
                << " joints, " << d.meshes.size() << " meshes, " << triangles << " triangles\n";
    }
  } catch (const std::exception& e) {
    std::cerr << "tillage_implement_gen: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
