"""
Simulation building blocks: random source, noise, references, metrics
"""
from __future__ import annotations
import numpy
import numpy.typing
import typing
__all__: list[str] = ['band_limited_noise', 'noise_samples', 'pcg64_raw', 'pcg64_state', 'quintic_reference', 'sinusoid_reference', 'standard_normal', 'step_metrics', 'step_reference']
def band_limited_noise(t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], sample_time: typing.SupportsFloat | typing.SupportsIndex, sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, power: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 0, stream: typing.SupportsInt | typing.SupportsIndex = 0) -> numpy.typing.NDArray[numpy.float64]:
    """
    Band-limited white noise (Simulink semantics) at times t (n,): returns (n, dof).
    Give sigma (dof,) -- the standard deviation per channel, e.g. 0.40 * U -- or Simulink's
    noise power (dof,), sigma = sqrt(power / sample_time). Values are held over
    [k Tn, (k+1) Tn), k = floor(t / Tn + 1e-9); channel i uses stream (seed, stream, i).
    """
def noise_samples(count: typing.SupportsInt | typing.SupportsIndex, sample_time: typing.SupportsFloat | typing.SupportsIndex, sigma: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, power: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, seed: typing.SupportsInt | typing.SupportsIndex = 0, stream: typing.SupportsInt | typing.SupportsIndex = 0) -> numpy.typing.NDArray[numpy.float64]:
    """
    The held values of intervals k = 0..count-1 (one per Tn), shape (count, dof).
    """
def pcg64_raw(seed: typing.SupportsInt | typing.SupportsIndex, stream: typing.SupportsInt | typing.SupportsIndex, substream: typing.SupportsInt | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.uint64]:
    """
    The first n raw 64-bit outputs of PCG64(seed, stream, substream), shape (n,), uint64.
    """
def pcg64_state(seed: typing.SupportsInt | typing.SupportsIndex, stream: typing.SupportsInt | typing.SupportsIndex = 0, substream: typing.SupportsInt | typing.SupportsIndex = 0) -> tuple[typing.Any, typing.Any]:
    """
    (state, inc) of PCG64 seeded with (seed, stream, substream), as 128-bit Python ints:
    the values to load into numpy.random.PCG64 to reproduce pcg64_raw().
    """
def quintic_reference(t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q_f: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], duration: typing.SupportsFloat | typing.SupportsIndex, t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple:
    """
    Quintic point-to-point q0 -> q_f over [t0, t0 + duration], zero velocity and acceleration
    at both ends, held outside: returns (q_d, qd_d, qdd_d), each (n, dof).
    """
def sinusoid_reference(t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], offset: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], amplitude: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], frequency: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], phase: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] = 0.0) -> tuple:
    """
    offset + amplitude sin(2 pi frequency t + phase) (amplitude (dof,), others scalar or (dof,)),
    with exact derivatives: returns (q_d, qd_d, qdd_d), each (n, dof).
    """
def standard_normal(seed: typing.SupportsInt | typing.SupportsIndex, stream: typing.SupportsInt | typing.SupportsIndex, substream: typing.SupportsInt | typing.SupportsIndex, n: typing.SupportsInt | typing.SupportsIndex) -> numpy.typing.NDArray[numpy.float64]:
    """
    n standard normal samples (Marsaglia polar method on PCG64), shape (n,).
    """
def step_metrics(t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q_ref: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], tau: typing.Annotated[numpy.typing.ArrayLike, numpy.float64] | None = None, settle_band: typing.SupportsFloat | typing.SupportsIndex = 0.02, final_window: typing.SupportsFloat | typing.SupportsIndex = 0.1, rise_low: typing.SupportsFloat | typing.SupportsIndex = 0.1, rise_high: typing.SupportsFloat | typing.SupportsIndex = 0.9) -> dict:
    """
    Step-response metrics (see fuzzyarm/sim/metrics.hpp): t (n,), q (n, dof), q_ref (n, dof)
    or (dof,), tau (n, dof) or None. Returns {'joints': [dict per joint], 'overall': dict}.
    """
def step_reference(t: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q0: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], q_f: typing.Annotated[numpy.typing.ArrayLike, numpy.float64], t0: typing.SupportsFloat | typing.SupportsIndex = 0.0) -> tuple:
    """
    Step from q0 to q_f (dof,) at t0: returns (q_d, qd_d, qdd_d), each (n, dof).
    """
