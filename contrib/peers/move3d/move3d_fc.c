/* move3d_fc: Move3D's planar force-closure test, gpForce_closure_2D_grasp (libmove3d,
 * graspPlanning/gp_force_closure.c: a GLPK LP with the grasp "quality" delta >= 1e-5), asked
 * about every triple of a suite case by contrib/peers/common/peer_driver.h. build.sh takes the
 * function out of the user's checkout (the rest of the file needs all of Move3D); nothing of
 * Move3D is in this repository. */
#include "peer_driver.h"

double gpForce_closure_2D_grasp(double (*position)[2], double (*normal)[2], double mu[], unsigned int nbContacts);

/* Move3D's answer on k contacts: FC when the quality it returns is > 0 (its documentation). */
static int move3d_fc(double (*p)[2], double (*n)[2], double* mu, unsigned k) {
  return gpForce_closure_2D_grasp(p, n, mu, k) > 0;
}

int main(int argc, char** argv) { return peer_run(move3d_fc, argc > 1 && argv[1][0] == '2' ? 2 : 3); }
