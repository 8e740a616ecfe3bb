"""Build of the one compiled part: the batch inverse-kinematics kernel.

Everything else is in pyproject.toml. The kernel (src/urr2rru/_ikkernel.c) is
optional: if no C compiler is available, or the flags below are refused, the
package installs without it and urr2rru.position.input_angles uses its numpy
kernel (same results, slower; see urr2rru.position.kernel_backend).
"""

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

# -fno-math-errno lets GCC vectorize sqrt; the arithmetic stays IEEE (no -ffast-math).
FLAG_SETS = (["-O3", "-fno-math-errno", "-fopenmp-simd"], ["-O2"])


class OptionalKernel(build_ext):
    """Try each flag set in turn; if none compiles, install without the kernel."""

    def build_extension(self, ext):
        error = None
        for flags in FLAG_SETS:
            ext.extra_compile_args = flags
            try:
                return super().build_extension(ext)
            except Exception as exc:  # compiler missing or flags refused
                error = exc
        self.warn(f"urr2rru: compiled IK kernel not built ({error}); the numpy kernel is used")
        return None


setup(
    # libraries=["m"]: Debian's libm.so links libmvec, which the vectorized loop calls
    ext_modules=[Extension("urr2rru._ikkernel", ["src/urr2rru/_ikkernel.c"],
                           libraries=["m"], optional=True)],
    cmdclass={"build_ext": OptionalKernel},
)
