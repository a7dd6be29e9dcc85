// The triple kernel (triple_kernel.h): triple_faces over a batch of
// triangles. Compiled as the contact kernel is (dem/CMakeLists.txt): no FMA
// contraction, so that the vector body and the scalar remainder round alike
// and a triangle gets the same bits in any lane (the sums then independent
// of the thread count), and no errno or trap semantics, so that the square
// roots and selects stay on the lanes; the compiler's report goes to
// triple_kernel.vec.txt in the build directory, where the loop must appear
// as "loop vectorized".

#include "dem/engine/triple_kernel.h"

#include "dem/contact/triple_overlap.h"

namespace hotpress::dem
{
  void compute_triple_faces(TripleBatch &batch)
  {
    const std::size_t n = batch.size();
    for (auto *v : {&batch.volume, &batch.area_p, &batch.area_a, &batch.area_b, &batch.generic})
      v->resize(n);
    const double *__restrict rp = batch.r_p.data(), *__restrict ra = batch.r_a.data(),
                             *__restrict rb = batch.r_b.data();
    const double *__restrict dpa = batch.d_pa.data(), *__restrict dpb = batch.d_pb.data(),
                             *__restrict dab = batch.d_ab.data();
    double *__restrict T = batch.volume.data(), *__restrict Ap = batch.area_p.data(),
                       *__restrict Aa = batch.area_a.data(), *__restrict Ab = batch.area_b.data(),
                       *__restrict G = batch.generic.data();
#pragma GCC ivdep
    for (std::size_t k = 0; k < n; ++k)
      G[k] = triple_faces(rp[k], ra[k], rb[k], dpa[k], dpb[k], dab[k], T[k], Ap[k], Aa[k], Ab[k]);
  }
} // namespace hotpress::dem
