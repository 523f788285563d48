//! Number-density summation (Tartakovsky & Meakin 2005; DESIGN §1):
//!
//! n_i = Σ_j W(r_ij, h) over all particles, solid included, self term included, and ρ_i = m_i n_i.
//! Summing number density rather than mass keeps the density smooth across fluid–fluid
//! interfaces whatever the density ratio.
//!
//! The same cell scan records each particle's neighbours (r_ij ≤ h, j ≠ i) into the
//! fixed-stride [`NeighbourList`] reused by the later passes. Rows of solid particles record
//! only their non-solid neighbours (solid–solid pairs are never needed) and get no density.
//!
//! **Method.** [`density_and_neighbours`] scans the contiguous candidate ranges of
//! [`SortedCells`] with a branch-free compaction: every candidate's index and r² are written
//! at the current row count, and the count advances by `(r² ≤ h²) & (j ≠ i)` — no
//! data-dependent branch, so about a third of accepted candidates in random order costs no
//! mispredictions. The kernel is then evaluated over the compacted r² in blocks of
//! [`LANES`] with independent accumulators (padding r² = 4h², where every kernel is exactly
//! zero), a loop the compiler turns into SIMD arithmetic. [`density_and_neighbours_branchy`]
//! is the previous scan (one branch per candidate, one accumulator), kept for the ablation
//! in docs/benchmarks.md.

use super::{CHUNK, LANES};
use crate::kernel::Kernel;
use crate::neighbours::{NeighbourList, SortedCells};
use crate::particles::{Kind, Vector};
use rayon::prelude::*;

/// Fill `n[i]` for the non-solid owned particles and the neighbour rows of all owned particles.
/// Returns `false` if a row overflowed the list stride (the caller grows it and calls again).
pub fn density_and_neighbours<K: Kernel<D>, const D: usize>(
    kernel: &K,
    pos: &[Vector<D>],
    kind: &[Kind],
    cells: &SortedCells<D>,
    n: &mut [f64],
    list: &mut NeighbourList,
) -> bool {
    density_and_neighbours_simd(kernel, pos, kind, cells, n, list, true)
}

/// [`density_and_neighbours`], with the AVX2 twin of the loop where the CPU has it and
/// `simd` asks for it (bitwise the same results).
pub fn density_and_neighbours_simd<K: Kernel<D>, const D: usize>(
    kernel: &K,
    pos: &[Vector<D>],
    kind: &[Kind],
    cells: &SortedCells<D>,
    n: &mut [f64],
    list: &mut NeighbourList,
    simd: bool,
) -> bool {
    let wide = super::avx2(simd);
    let n_owned = n.len();
    let stride = list.stride;
    let per = stride + crate::neighbours::SCRATCH_PAD;
    let (count, index, scratch) = (
        &mut list.count[..n_owned],
        &mut list.index[..n_owned * stride],
        &mut list.scratch[..n_owned.div_ceil(CHUNK) * per],
    );
    n.par_chunks_mut(CHUNK)
        .zip(count.par_chunks_mut(CHUNK))
        .zip(index.par_chunks_mut(CHUNK * stride))
        .zip(scratch.par_chunks_mut(per))
        .enumerate()
        .map(|(chunk, (((n_c, cnt_c), idx_c), r2s))| {
            let args = DensityChunk {
                kernel,
                pos,
                kind,
                cells,
                stride,
                i0: chunk * CHUNK,
                n_c,
                cnt_c,
                idx_c,
                r2s,
            };
            #[cfg(target_arch = "x86_64")]
            if wide {
                // SAFETY: the only precondition of a `#[target_feature(enable = "avx2")]`
                // function is that the CPU has AVX2, which `avx2` detected at run time.
                // Same code with 4-wide registers, bitwise the same results, measured
                // faster (docs/benchmarks.md).
                return unsafe { density_chunk_avx2(args) };
            }
            let _ = wide;
            density_chunk::<K, D, false>(args)
        })
        .reduce(|| true, |a, b| a && b)
}

/// One chunk of the number-density pass.
struct DensityChunk<'a, K, const D: usize> {
    kernel: &'a K,
    pos: &'a [Vector<D>],
    kind: &'a [Kind],
    cells: &'a SortedCells<D>,
    stride: usize,
    i0: usize,
    n_c: &'a mut [f64],
    cnt_c: &'a mut [u32],
    idx_c: &'a mut [u32],
    r2s: &'a mut [f64],
}

/// Rows `i0..` of one chunk; `false` on overflow.
#[inline(always)]
fn density_chunk<K: Kernel<D>, const D: usize, const WIDE: bool>(
    c: DensityChunk<'_, K, D>,
) -> bool {
    let DensityChunk {
        kernel,
        pos,
        kind,
        cells,
        stride,
        i0,
        n_c,
        cnt_c,
        idx_c,
        r2s,
    } = c;
    let h2 = kernel.h() * kernel.h();
    let far = 4.0 * h2;
    let w0 = kernel.w(0.0);
    let mut ok = true;
    for (k, (n_i, cnt)) in n_c.iter_mut().zip(cnt_c.iter_mut()).enumerate() {
        let i = i0 + k;
        let row = &mut idx_c[k * stride..(k + 1) * stride];
        let solid_row = kind[i] == Kind::Solid;
        let m = if solid_row {
            scan::<D, true>(cells, pos, kind, i, h2, row, r2s)
        } else {
            scan::<D, false>(cells, pos, kind, i, h2, row, r2s)
        };
        if m >= stride {
            ok = false;
            *cnt = 0;
            continue;
        }
        *cnt = m as u32;
        if !solid_row {
            let padded = m.next_multiple_of(LANES);
            r2s[m..padded].fill(far);
            *n_i = w0 + sum_w::<K, D, WIDE>(kernel, &r2s[..padded]);
        }
    }
    ok
}

/// [`density_chunk`] compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
fn density_chunk_avx2<K: Kernel<D>, const D: usize>(c: DensityChunk<'_, K, D>) -> bool {
    density_chunk::<K, D, true>(c)
}

/// Branch-free compaction of the candidates of particle `i` into `row` (indices) and `r2s`
/// (squared distances); returns the number of neighbours (≥ `row.len()` means overflow).
/// The range holding `i` itself is split around it, so the loop needs no `j ≠ i` test, and a
/// range that cannot overflow the row is compacted without clamping the slot.
#[inline(always)]
fn scan<const D: usize, const SOLID_ROW: bool>(
    cells: &SortedCells<D>,
    pos: &[Vector<D>],
    kind: &[Kind],
    i: usize,
    h2: f64,
    row: &mut [u32],
    r2s: &mut [f64],
) -> usize {
    let xi = pos[i];
    let mut m = 0usize;
    cells.for_each_range(&xi, |range| {
        if range.contains(&i) {
            m = compact::<D, SOLID_ROW>(&xi, h2, pos, kind, range.start, i, row, r2s, m);
            m = compact::<D, SOLID_ROW>(&xi, h2, pos, kind, i + 1, range.end, row, r2s, m);
        } else {
            m = compact::<D, SOLID_ROW>(&xi, h2, pos, kind, range.start, range.end, row, r2s, m);
        }
    });
    m
}

/// Compaction of the candidates `start..end` after `m` neighbours found so far.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn compact<const D: usize, const SOLID_ROW: bool>(
    xi: &Vector<D>,
    h2: f64,
    pos: &[Vector<D>],
    kind: &[Kind],
    start: usize,
    end: usize,
    row: &mut [u32],
    r2s: &mut [f64],
    mut m: usize,
) -> usize {
    let xi = *xi;
    let xs = &pos[start..end];
    let last = row.len() - 1;
    if m + xs.len() <= last {
        // No overflow possible: the slot is the count itself.
        let (row, r2s) = (&mut row[..=last], &mut r2s[..=last]);
        for (o, xj) in xs.iter().enumerate() {
            let d = xi - xj;
            let r2 = d.norm_squared();
            let mut keep = r2 <= h2;
            if SOLID_ROW {
                keep &= kind[start + o] != Kind::Solid;
            }
            row[m] = (start + o) as u32;
            r2s[m] = r2;
            m += keep as usize;
        }
    } else {
        for (o, xj) in xs.iter().enumerate() {
            let d = xi - xj;
            let r2 = d.norm_squared();
            let mut keep = r2 <= h2;
            if SOLID_ROW {
                keep &= kind[start + o] != Kind::Solid;
            }
            let slot = m.min(last);
            row[slot] = (start + o) as u32;
            r2s[slot] = r2;
            m += keep as usize;
        }
    }
    m
}

/// Σ W(√r²) over `r2` (length a multiple of [`LANES`]) with one accumulator per lane,
/// combined in a fixed order. `WIDE` (from the AVX2 twin): the blocks are called out of
/// line, where the accumulators' loads and stores let the SLP vectoriser build one 4-wide
/// tree (inlined, the kernel ran 2-wide: density pass 10–20 % slower, step 6 % on the
/// drop; measured with `examples/step_profile`, docs/benchmarks.md). The baseline build keeps
/// the block inlined (out of line it measured no faster there).
#[inline(always)]
fn sum_w<K: Kernel<D>, const D: usize, const WIDE: bool>(kernel: &K, r2: &[f64]) -> f64 {
    let mut acc = [0.0f64; LANES];
    for blk in r2.chunks_exact(LANES) {
        let blk: &[f64; LANES] = blk.try_into().unwrap();
        #[cfg(target_arch = "x86_64")]
        if WIDE {
            // SAFETY: `WIDE` is only set in the AVX2 twin, which runs only where AVX2 was
            // detected at run time.
            unsafe { w_block_avx2(kernel, blk, &mut acc) };
            continue;
        }
        w_block(kernel, blk, &mut acc);
    }
    (acc[0] + acc[1]) + (acc[2] + acc[3])
}

/// One block of [`sum_w`].
#[inline(always)]
fn w_block<K: Kernel<D>, const D: usize>(kernel: &K, r2: &[f64; LANES], acc: &mut [f64; LANES]) {
    for l in 0..LANES {
        acc[l] += kernel.w(r2[l].sqrt());
    }
}

/// [`w_block`] out of line, compiled for AVX2.
#[cfg(target_arch = "x86_64")]
#[inline(never)]
#[target_feature(enable = "avx2")]
fn w_block_avx2<K: Kernel<D>, const D: usize>(
    kernel: &K,
    r2: &[f64; LANES],
    acc: &mut [f64; LANES],
) {
    w_block(kernel, r2, acc);
}

/// The previous scan, kept as an ablation baseline: one data-dependent branch per candidate
/// and the kernel evaluated inside the scan with a single accumulator. Same results up to
/// round-off (the summation order differs).
pub fn density_and_neighbours_branchy<K: Kernel<D>, const D: usize>(
    kernel: &K,
    pos: &[Vector<D>],
    kind: &[Kind],
    cells: &SortedCells<D>,
    n: &mut [f64],
    list: &mut NeighbourList,
) -> bool {
    let n_owned = n.len();
    let stride = list.stride;
    let h2 = kernel.h() * kernel.h();
    let w0 = kernel.w(0.0);
    let (count, index) = (
        &mut list.count[..n_owned],
        &mut list.index[..n_owned * stride],
    );
    n.par_chunks_mut(CHUNK)
        .zip(count.par_chunks_mut(CHUNK))
        .zip(index.par_chunks_mut(CHUNK * stride))
        .enumerate()
        .map(|(chunk, ((n_c, cnt_c), idx_c))| {
            let mut ok = true;
            let i0 = chunk * CHUNK;
            for (k, (n_i, cnt)) in n_c.iter_mut().zip(cnt_c.iter_mut()).enumerate() {
                let i = i0 + k;
                let xi = pos[i];
                let row = &mut idx_c[k * stride..(k + 1) * stride];
                let solid_row = kind[i] == Kind::Solid;
                let mut m = 0usize;
                let mut sum = w0;
                cells.for_each_range(&xi, |range| {
                    let start = range.start;
                    for (o, xj) in pos[range].iter().enumerate() {
                        let j = start + o;
                        let d = xi - xj;
                        let r2 = d.norm_squared();
                        if r2 <= h2 && j != i {
                            if solid_row && kind[j] == Kind::Solid {
                                continue;
                            }
                            sum += kernel.w(r2.sqrt());
                            if m < stride {
                                row[m] = j as u32;
                            }
                            m += 1;
                        }
                    }
                });
                if m >= stride {
                    ok = false;
                    m = 0;
                }
                *cnt = m as u32;
                if !solid_row {
                    *n_i = sum;
                }
            }
            ok
        })
        .reduce(|| true, |a, b| a && b)
}

/// Rest number density n₀ = Σ_k W(|k| Δx) of an infinite square (cubic) lattice of spacing
/// `dx`: the number density a particle has at rest in the bulk, used as the EOS reference so
/// that an unperturbed lattice is exactly at the background pressure.
pub fn lattice_number_density<K: Kernel<D>, const D: usize>(kernel: &K, dx: f64) -> f64 {
    let m = (kernel.h() / dx).ceil() as i64 + 1;
    let mut sum = 0.0;
    let side = (2 * m + 1) as usize;
    let total = side.pow(D as u32);
    for lin in 0..total {
        let mut rest = lin;
        let mut r2 = 0.0;
        for _ in 0..D {
            let k = (rest % side) as i64 - m;
            rest /= side;
            r2 += (k as f64 * dx).powi(2);
        }
        sum += kernel.w(r2.sqrt());
    }
    sum
}

/// [`lattice_number_density`] for the kernel named by `kind` with support radius `h`.
pub fn lattice_number_density_of<const D: usize>(
    kind: crate::kernel::KernelKind,
    h: f64,
    dx: f64,
) -> Result<f64, crate::error::CoreError> {
    use crate::kernel::{CubicSpline, KernelKind, Quintic, WendlandC2};
    Ok(match kind {
        KernelKind::Quintic => lattice_number_density(&Quintic::<D>::new(h)?, dx),
        KernelKind::WendlandC2 => lattice_number_density(&WendlandC2::<D>::new(h)?, dx),
        KernelKind::CubicSpline => lattice_number_density(&CubicSpline::<D>::new(h)?, dx),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{CubicSpline, Quintic, WendlandC2};

    #[test]
    fn lattice_density_close_to_inverse_cell_volume() {
        // For h/Δx ≥ 3 the lattice sum approximates ∫W = 1 per cell: n₀ Δx^D ≈ 1.
        let dx = 0.1;
        for ratio in [3.0, 4.0, 5.0] {
            let k2 = Quintic::<2>::new(ratio * dx).unwrap();
            let n2 = lattice_number_density(&k2, dx) * dx * dx;
            assert!((n2 - 1.0).abs() < 2e-3, "2D quintic h/dx={ratio}: {n2}");
            let k3 = Quintic::<3>::new(ratio * dx).unwrap();
            let n3 = lattice_number_density(&k3, dx) * dx * dx * dx;
            assert!((n3 - 1.0).abs() < 2e-3, "3D quintic h/dx={ratio}: {n3}");
        }
        let w = WendlandC2::<2>::new(4.0 * dx).unwrap();
        assert!((lattice_number_density(&w, dx) * dx * dx - 1.0).abs() < 1e-2);
        let c = CubicSpline::<2>::new(4.0 * dx).unwrap();
        assert!((lattice_number_density(&c, dx) * dx * dx - 1.0).abs() < 1e-2);
    }
}
