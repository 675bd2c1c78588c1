// expect: a field tag appears twice
#include <twophase_sph/core/particle_set.hpp>
namespace tps = twophase_sph;
using bad = tps::particle_set<2, float, tps::field_list<tps::fields::position, tps::fields::position>>;
int main() {
  bad s(1);
  return s.size() == 1 ? 0 : 1;
}
