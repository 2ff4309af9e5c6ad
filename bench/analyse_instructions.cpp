// analyse() at a scene's first seed, N times with the memo cleared, between callgrind's collection
// toggles: bench/instructions.sh runs it under `valgrind --tool=callgrind` and reports instructions per
// analyse(). Instruction counts do not move with the machine's load or clock, as wall time does on a
// shared two-core machine; they compare two builds exactly.
#include <valgrind/callgrind.h>

#include <cstdlib>
#include <iostream>

#include "contact/analyse.h"
#include "contact/contact_formation.h"
#include "contact/realise.h"
#include "io/scene_file.h"

int main(int argc, char** argv) {
  using namespace catlas;
  if (argc < 2) {
    std::cerr << "usage: catlas_analyse_instructions SCENE [N]\n";
    return 2;
  }
  const Scene s = loadSceneFile(argv[1]);
  if (s.seeds.empty() || !s.seeds[0].pose) {
    std::cerr << argv[1] << ": the scene has no seed with a pose\n";
    return 2;
  }
  const ContactModel m(s.a, s.b, s.tolerance);
  const RealiseResult r = realise(m, parseContactFormation(s.seeds[0].cf, s.a, s.b), poseFromVector(*s.seeds[0].pose));
  const int n = argc > 2 ? std::max(1, std::atoi(argv[2])) : 3;
  std::string cf;
  CALLGRIND_TOGGLE_COLLECT;
  for (int i = 0; i < n; ++i) {
    clearAnalyseMemo();
    cf = analyse(m, r.pose).cf.text(s.a, s.b);
  }
  CALLGRIND_TOGGLE_COLLECT;
  std::cout << cf << "\n" << n << "\n";
  return 0;
}
