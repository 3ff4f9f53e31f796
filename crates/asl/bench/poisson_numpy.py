#!/usr/bin/env python3
"""The Poisson algorithm of crates/asl/src/poisson.rs written with numpy / scipy FFTs.

Real FFT along z, complex FFT along y, one Thomas solve along x per Fourier mode (vectorised
over all modes, one numpy statement per x-plane), inverse transforms. Paper grid 140 x 448 x 112
(Section 5), the same right-hand side and pinned mean mode as examples/paper_grid_benchmark.rs,
so the printed checksum must match the Rust one.

Prints `key value` lines: numpy_poisson_s (numpy.fft, single-threaded by design),
scipy_poisson_s (scipy.fft with `workers` threads), numpy_checksum.
"""
import argparse
import time

import numpy as np

try:
    import scipy.fft as sfft
except ImportError:  # scipy is optional
    sfft = None


def operator(pcl_cells=28, mucus_cells=112, pcl=7e-6, mucus=30e-6):
    dx = np.r_[np.full(pcl_cells, pcl / pcl_cells), np.full(mucus_cells, mucus / mucus_cells)]
    xf = np.r_[0.0, np.cumsum(dx)]
    xc = 0.5 * (xf[:-1] + xf[1:])
    dxc = np.diff(xc)
    nx = dx.size
    lower = np.zeros(nx)
    upper = np.zeros(nx)
    lower[1:] = 1.0 / (dxc * dx[1:])
    upper[:-1] = 1.0 / (dxc * dx[:-1])
    diag = -(lower + upper)
    return lower, diag, upper


def eigenvalues(ny, nz, dy, dz):
    j = np.arange(ny)
    kc = np.arange(nz // 2 + 1)
    ey = (2.0 - 2.0 * np.cos(2.0 * np.pi * j / ny)) / dy**2
    ez = (2.0 - 2.0 * np.cos(2.0 * np.pi * kc / nz)) / dz**2
    return ey[:, None] + ez[None, :]


def thomas(spec, lower, diag, upper, kappa, cp, out):
    nx = spec.shape[0]
    inv = 1.0 / (diag[0] - kappa)
    cp[0] = upper[0] * inv
    out[0] = spec[0] * inv
    cp[0, 0, 0] = 0.0  # pin the singular mean mode
    out[0, 0, 0] = 0.0
    for i in range(1, nx):
        inv = 1.0 / (diag[i] - kappa - lower[i] * cp[i - 1])
        cp[i] = upper[i] * inv
        out[i] = (spec[i] - lower[i] * out[i - 1]) * inv
    for i in range(nx - 2, -1, -1):
        out[i] -= cp[i] * out[i + 1]
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--repeats", type=int, default=5)
    args = ap.parse_args()
    ny, nz = 448, 112
    dy, dz = 112e-6 / ny, 28e-6 / nz
    lower, diag, upper = operator()
    nx = diag.size
    kappa = eigenvalues(ny, nz, dy, dz)
    i, j, k = np.meshgrid(np.arange(nx), np.arange(ny), np.arange(nz), indexing="ij")
    rhs = ((i * 7 + j * 13 + k * 3) % 17).astype(np.float64) - 8.0
    rhs -= rhs.mean()
    del i, j, k
    cp = np.empty((nx, ny, nz // 2 + 1))
    out = np.empty((nx, ny, nz // 2 + 1), dtype=np.complex128)

    def solve_numpy(f):
        spec = np.fft.rfft2(f, axes=(1, 2))
        thomas(spec, lower, diag, upper, kappa, cp, out)
        return np.fft.irfft2(out, s=(ny, nz), axes=(1, 2))

    def solve_scipy(f):
        spec = sfft.rfft2(f, axes=(1, 2), workers=args.workers)
        thomas(spec, lower, diag, upper, kappa, cp, out)
        return sfft.irfft2(out, s=(ny, nz), axes=(1, 2), workers=args.workers)

    def timed(fn):
        phi = fn(rhs)  # warm-up
        times = []
        for _ in range(args.repeats):
            t = time.perf_counter()
            phi = fn(rhs)
            times.append(time.perf_counter() - t)
        return sorted(times)[len(times) // 2], phi

    t_np, phi = timed(solve_numpy)
    print(f"numpy_poisson_s {t_np:.4f}")
    print(f"numpy_checksum {np.sqrt(np.mean(phi**2)):.12e}")
    if sfft is not None:
        t_sp, _ = timed(solve_scipy)
        print(f"scipy_poisson_s {t_sp:.4f}")


if __name__ == "__main__":
    main()
