// Re-analyses every pose of a graph file (each state's, then every arc's motion, in file order) and
// prints one line per pose, "index CF" (or "index penetration"), then the count, the seconds and the
// median wall time of one call on stderr. For A/B comparisons of analyse(): two builds' outputs must
// be the same lines (diff), and the seconds compare their speed on the poses generation actually
// meets, rather than at one pose.
//
//   catlas_reanalyse SCENE graph.json [LIMIT]     (at most LIMIT poses; default all)
#include <algorithm>
#include <chrono>
#include <iostream>
#include <string>
#include <vector>

#include "contact/analyse.h"
#include "contact/contact_model.h"
#include "io/graph_json.h"
#include "io/input_error.h"
#include "io/scene_file.h"

int main(int argc, char** argv) {
  if (argc < 3) {
    std::cerr << "usage: catlas_reanalyse SCENE graph.json [LIMIT]\n";
    return 2;
  }
  try {
    const catlas::Scene s = catlas::loadSceneFile(argv[1]);
    const catlas::ContactGraph g = catlas::loadGraphFile(argv[2], s.a, s.b);
    const catlas::ContactModel model(s.a, s.b, g.parameters.tolerance);
    std::vector<catlas::Pose> poses;
    for (const auto& state : g.states) poses.push_back(state.pose);
    for (const auto& arc : g.arcs) poses.insert(poses.end(), arc.poses.begin(), arc.poses.end());
    const size_t limit = argc > 3 ? std::stoul(argv[3]) : poses.size();
    if (poses.size() > limit) poses.resize(limit);
    const auto start = std::chrono::steady_clock::now();
    std::vector<double> micros;  // each call's wall time, for the median per pose (issue 3's target)
    micros.reserve(poses.size());
    for (size_t i = 0; i < poses.size(); ++i) {
      const auto before = std::chrono::steady_clock::now();
      const catlas::Analysis an = catlas::analyse(model, poses[i]);
      micros.push_back(std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - before).count());
      std::cout << i << " " << (an.penetration ? std::string("penetration") : an.cf.text(s.a, s.b)) << "\n";
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double median = 0;
    if (!micros.empty()) {
      std::nth_element(micros.begin(), micros.begin() + long(micros.size() / 2), micros.end());
      median = micros[micros.size() / 2];
    }
    std::cerr << poses.size() << " poses " << seconds << " s, median " << median << " us per pose\n";
  } catch (const std::exception& e) {
    std::cerr << "catlas_reanalyse: error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
