// klampt_fc: KrisLibrary's planar force-closure test, TestForceClosure(vector<ContactPoint2D>)
// (robotics/Stability.cpp, the test behind Klampt's force_closure_2d), asked about every triple
// of a suite case by contrib/peers/common/peer_driver.h. Built by build.sh against the user's
// checkout; nothing of KrisLibrary is in this repository.
#include <vector>

#include <KrisLibrary/robotics/Stability.h>

#include "peer_driver.h"

// KrisLibrary's answer on k contacts: position x, inward normal n, friction coefficient.
static int krislibrary_fc(double (*p)[2], double (*n)[2], double* mu, unsigned k) {
  std::vector<ContactPoint2D> cps(k);
  for (unsigned a = 0; a < k; ++a) {
    cps[a].x.set(p[a][0], p[a][1]);
    cps[a].n.set(n[a][0], n[a][1]);
    cps[a].kFriction = mu[a];
  }
  return TestForceClosure(cps) ? 1 : 0;
}

int main() { return peer_run(krislibrary_fc, 3); }
