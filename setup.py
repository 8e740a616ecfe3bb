"""Build of the one compiled part: the batch inverse-kinematics kernel.

Everything else is in pyproject.toml. The kernel (src/urr2rru/_ikkernel.c) is an
optional extension (setuptools' ``optional=True``): if it cannot be compiled (no C
compiler), setuptools warns and installs the package without it, and
urr2rru.position.input_angles uses its numpy kernel (same results, slower; see
urr2rru.position.kernel_backend). .ci/run sets URR2RRU_REQUIRE_KERNEL=1, so that a
kernel that fails to build fails CI instead of skipping its tests.
"""

from setuptools import Extension
from setuptools import setup

setup(
    ext_modules=[Extension(
        "urr2rru._ikkernel", ["src/urr2rru/_ikkernel.c"],
        # -fno-math-errno lets GCC vectorize sqrt; the arithmetic stays IEEE (no -ffast-math)
        extra_compile_args=["-O3", "-fno-math-errno", "-fopenmp-simd"],
        # Debian's libm.so links libmvec, which the vectorized loop calls
        libraries=["m"],
        optional=True,
    )],
)
