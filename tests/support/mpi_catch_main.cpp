// Catch2 main for the MPI tests (v2 and v3): MPI is initialised around the session, every rank
// runs every test case in the same order (the cases are collective), and the exit code is
// nonzero on every rank when any rank failed. Compiled as plain C++, never by nvcc.
#include <mpi.h>

#if defined(TWOPHASE_SPH_CATCH2_V3)
#include <catch2/catch_session.hpp>
#else
#define CATCH_CONFIG_RUNNER
#include <catch2/catch.hpp>
#endif

int main(int argc, char** argv) {
  MPI_Init(&argc, &argv);
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  Catch::Session session;
  int failed = session.applyCommandLine(argc, argv);
  if (failed == 0) {
    if (rank != 0) session.configData().showSuccessfulTests = false;  // one rank's report is enough
    failed = session.run();
  }
  int any = failed != 0 ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &any, 1, MPI_INT, MPI_LOR, MPI_COMM_WORLD);
  MPI_Finalize();
  return any;
}
