"""Linear frequency response to harmonic base motion and to a base-motion spectrum.

Convention: a harmonic signal is ``s(t) = Re(S e^{i W t})``.  The base motion of
thesis eqs. 5.28-5.31, ``X_B = X_o sin(W t)`` along heading ``mu``, has the channel
phasors of :meth:`gimbalsym.excitation.HarmonicExcitation.phasors`, mapped onto the
model's inputs by :func:`harmonic_input_phasor`; the linear state response is

    X(W) = (i W I - A)^{-1} B U,

and the period mean of a quadratic output (PTO power ``c qd^2``) is
``y0 + Re(Z^H H_y Z) / 4`` with ``Z = [X; U]`` and ``H_y`` the output Hessian
(:class:`~gimbalsym.linear.linearise.LinearModel`).  Results are normalised per unit
base *acceleration* amplitude ``A_o = X_o W^2`` [m/s^2]: angles in rad/(m/s^2), mean
powers in W/(m/s^2)^2.

For a one-sided base-acceleration spectrum ``S_a(w)`` [(m/s^2)^2 s/rad] along a fixed
heading, a spectral line of width ``dw`` carries the amplitude ``sqrt(2 S_a dw)``, so

    E[P] = int 2 S_a(w) P_1(w) dw,     var(q) = int S_a(w) |H_q(w)|^2 dw,

with ``P_1`` and ``H_q`` the per-unit-acceleration responses.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, replace
from types import MappingProxyType
from typing import Any

import numpy as np

from ..errors import InputError
from ..excitation import PIVOT_CHANNELS, HarmonicExcitation, InputMap
from ..numeric.model import NumericModel
from .linearise import LinearModel, linearise

#: Outputs whose period mean is reported (quadratic in the rates).
POWER_PREFIXES = ("P_pto", "P_elec", "P_load", "P_friction")


def _readonly(a: Any) -> np.ndarray:
    arr = np.array(a)
    arr.setflags(write=False)
    return arr


def harmonic_input_phasor(
    inputs: Sequence[str] | Any,
    excitation: HarmonicExcitation,
    *,
    channel_map: Mapping[str, str] | None = None,
) -> np.ndarray:
    """Complex input phasor ``U`` (``u(t) = Re(U e^{i W t})``) of a harmonic excitation.

    Parameters
    ----------
    inputs
        Model input names, or a (numeric or linear) model: then the channels its roles
        and linearisation declare map its inputs too.
    excitation
        The harmonic excitation (eqs. 5.28-5.31), see
        :meth:`~gimbalsym.excitation.HarmonicExcitation.phasors`.
    channel_map
        Input name -> excitation channel for inputs not named as a channel.

    Raises
    ------
    InputError
        An input that no channel of the excitation drives.
    """
    if hasattr(inputs, "inputs"):
        imap = InputMap.for_model(inputs, excitation.channels, channel_map)
    else:
        imap = InputMap(tuple(inputs), excitation.channels, dict(channel_map or {}))
    imap.require_driven("the model")
    return imap.apply(excitation.phasor_vector())


def _as_linear(model: NumericModel | LinearModel, parameters,
               channel_map: Mapping[str, str] | None = None, **kw) -> LinearModel:
    if isinstance(model, LinearModel):
        if parameters is not None:
            raise ValueError("parameters cannot be given with an already linearised model")
        if channel_map:
            stray = sorted(k for k in channel_map if k not in model.inputs)
            if stray:
                raise InputError(f"channel_map keys {stray} are not inputs of model "
                                 f"{model.model_name!r}; inputs are {model.inputs}")
            return replace(model, channel_map=MappingProxyType(
                {**model.channel_map, **dict(channel_map)}))
        return model
    return linearise(model, parameters=parameters, channel_map=channel_map, **kw)


def _responses(lin: LinearModel, frequency_hz: np.ndarray, channel_phasors: np.ndarray):
    """State phasors per unit acceleration, shape (n_f, n_mu, n_x), and input phasors.

    ``channel_phasors`` (n_f, n_mu, 9) from
    :meth:`~gimbalsym.excitation.HarmonicExcitation.unit_acceleration_phasors`.
    """
    imap = InputMap.for_model(lin, PIVOT_CHANNELS)
    imap.require_driven(f"model {lin.model_name!r}")
    U = channel_phasors @ imap.selection().T  # (n_f, n_mu, n_u)
    w = 2 * np.pi * np.asarray(frequency_hz, dtype=float)
    n = lin.A.shape[0]
    K = 1j * w[:, None, None] * np.eye(n)[None] - lin.A[None]  # (n_f, n, n)
    X = np.linalg.solve(K, np.einsum("ij,fmj->fim", lin.B, U)).transpose(0, 2, 1)
    return X, U


def _quadratic_means(lin: LinearModel, X: np.ndarray, U: np.ndarray) -> dict[str, np.ndarray]:
    Z = np.concatenate([X, U], axis=-1)
    out = {}
    for k, name in enumerate(lin.outputs):
        if not name.startswith(POWER_PREFIXES):
            continue
        Hk = lin.H[k]
        out[name] = lin.y0[k] + 0.25 * np.einsum("...i,ij,...j->...", Z.conj(), Hk, Z).real
    return out


@dataclass(frozen=True)
class FrequencyResponse:
    """Linear response per unit base-acceleration amplitude.

    Attributes
    ----------
    model_name
        Model name.
    frequency_hz
        Excitation frequencies [Hz], shape ``(n_f,)``.
    heading_deg
        Headings [deg], shape ``(n_mu,)``.
    coordinates
        Free coordinate names.
    angle
        Complex angle phasors [rad/(m/s^2)], shape ``(n_f, n_mu, n_q)``.
    mean_power
        Output name -> period-mean power [W/(m/s^2)^2], shape ``(n_f, n_mu)``.
    linear_model
        The linearisation used.
    """

    model_name: str
    frequency_hz: np.ndarray
    heading_deg: np.ndarray
    coordinates: tuple[str, ...]
    angle: np.ndarray
    mean_power: Mapping[str, np.ndarray]
    linear_model: LinearModel

    @property
    def angle_amplitude(self) -> np.ndarray:
        """``|angle|`` [rad/(m/s^2)], shape ``(n_f, n_mu, n_q)``."""
        return np.abs(self.angle)

    def scaled(self, displacement_amplitude: float) -> tuple[np.ndarray, dict[str, np.ndarray]]:
        """Angle amplitudes [rad] and mean powers [W] for base displacement ``X_o`` [m].

        The acceleration amplitude is ``X_o W^2`` at each frequency.
        """
        a = displacement_amplitude * (2 * np.pi * self.frequency_hz) ** 2
        ang = self.angle_amplitude * a[:, None, None]
        pw = {k: v * (a**2)[:, None] for k, v in self.mean_power.items()}
        return ang, pw


def frequency_response(
    model: NumericModel | LinearModel,
    *,
    frequency_hz: Sequence[float] | np.ndarray | float,
    heading_deg: Sequence[float] | np.ndarray | float = 0.0,
    parameters: Mapping[str, float] | np.ndarray | None = None,
    hold: Sequence[str] = (),
    channel_map: Mapping[str, str] | None = None,
) -> FrequencyResponse:
    """Pendulum angles and mean PTO power per unit base acceleration vs frequency and heading.

    Parameters
    ----------
    model
        A catalogue model (linearised about hanging rest, Coulomb friction dropped) or a
        :class:`LinearModel`.
    frequency_hz
        Excitation frequencies [Hz] (> 0).
    heading_deg
        Headings ``mu`` [deg].
    parameters
        Parameter overrides (only with a catalogue model).
    hold
        Joints locked at rest (only with a catalogue model).
    channel_map
        Input name -> pivot channel for inputs not named as one (e.g.
        ``follow("x_cart", "X_p")``), on top of the channels the model's roles declare.
    """
    # validated (and the phasors built) before the linearisation is paid for
    U_ch = HarmonicExcitation.unit_acceleration_phasors(frequency_hz, heading_deg)
    f = np.atleast_1d(np.asarray(frequency_hz, dtype=float)).ravel()
    mu = np.atleast_1d(np.asarray(heading_deg, dtype=float)).ravel()
    lin = _as_linear(model, parameters, channel_map, hold=hold)
    X, U = _responses(lin, f, U_ch)
    powers = _quadratic_means(lin, X, U)
    return FrequencyResponse(
        model_name=lin.model_name, frequency_hz=_readonly(f), heading_deg=_readonly(mu),
        coordinates=lin.coordinates, angle=_readonly(X[..., : lin.n_q]),
        mean_power=MappingProxyType({k: _readonly(v) for k, v in powers.items()}),
        linear_model=lin,
    )


SpectrumLike = Callable[[np.ndarray], np.ndarray] | Any


def acceleration_spectrum(spectrum: SpectrumLike, omega: np.ndarray,
                          *, rao: Callable[[np.ndarray], np.ndarray] | None = None
                          ) -> np.ndarray:
    """Base-acceleration spectrum [(m/s^2)^2 s/rad] at ``omega`` [rad/s].

    ``spectrum`` is either a callable ``S_a(omega)`` already in (m/s^2)^2 s/rad, or a
    :class:`gimbalsym.waves.spectra.WaveSpectrum` (elevation, m^2 s/rad) turned into
    base acceleration with the displacement transfer function ``rao(omega)`` [m/m]
    (default 1: the pivot follows the elevation amplitude) as
    ``S_a = |rao|^2 omega^4 S_zeta``.
    """
    omega = np.asarray(omega, dtype=float)
    if hasattr(spectrum, "density"):
        s = np.asarray(spectrum.density(omega), dtype=float)
        r = 1.0 if rao is None else np.abs(np.asarray(rao(omega))) ** 2
        return r * omega**4 * s
    if not callable(spectrum):
        raise ValueError("spectrum must be a callable S(omega) or a WaveSpectrum object")
    if rao is not None:
        raise ValueError("rao is only used with a WaveSpectrum (elevation) object")
    s = np.asarray(spectrum(omega), dtype=float)
    if s.shape != omega.shape or np.any(~np.isfinite(s)) or np.any(s < 0):
        raise ValueError("the spectrum must return finite, non-negative values per omega")
    return s


@dataclass(frozen=True)
class SpectralResponse:
    """Expected response of the linear model to an irregular base motion.

    Attributes
    ----------
    omega
        Quadrature grid [rad/s].
    acceleration_spectrum
        ``S_a`` on the grid [(m/s^2)^2 s/rad].
    heading_deg
        Heading of the base motion [deg].
    expected_power
        Output name -> expected mean power [W].
    angle_std
        Standard deviation of each free coordinate [rad].
    rate_std
        Standard deviation of each free rate [rad/s].
    coordinates
        Free coordinate names.
    """

    omega: np.ndarray
    acceleration_spectrum: np.ndarray
    heading_deg: float
    expected_power: Mapping[str, float]
    angle_std: np.ndarray
    rate_std: np.ndarray
    coordinates: tuple[str, ...]


def spectral_response(
    model: NumericModel | LinearModel,
    spectrum: SpectrumLike,
    *,
    heading_deg: float = 0.0,
    omega: np.ndarray | None = None,
    parameters: Mapping[str, float] | np.ndarray | None = None,
    rao: Callable[[np.ndarray], np.ndarray] | None = None,
    channel_map: Mapping[str, str] | None = None,
) -> SpectralResponse:
    """Expected mean powers and angle statistics for a base-acceleration spectrum.

    Parameters
    ----------
    model
        Catalogue model or :class:`LinearModel`.
    spectrum
        Callable ``S_a(omega)`` [(m/s^2)^2 s/rad] or a wave spectrum object (see
        :func:`acceleration_spectrum`).
    heading_deg
        Heading of the (long-crested) base motion [deg].
    omega
        Quadrature grid [rad/s] (default 0.05..30 rad/s, 3000 points; trapezoidal rule).
    parameters
        Parameter overrides (catalogue model only).
    rao
        Displacement transfer function for a wave spectrum object.
    channel_map
        Input name -> pivot channel (see :func:`frequency_response`).
    """
    w = np.linspace(0.05, 30.0, 3000) if omega is None else np.asarray(omega, dtype=float)
    if w.ndim != 1 or w.size < 2 or np.any(np.diff(w) <= 0) or w[0] <= 0:
        raise ValueError("omega must be an increasing 1-D grid of positive values [rad/s]")
    lin = _as_linear(model, parameters, channel_map)
    sa = acceleration_spectrum(spectrum, w, rao=rao)
    f = w / (2 * np.pi)
    X, U = _responses(lin, f, HarmonicExcitation.unit_acceleration_phasors(f, heading_deg))
    X, U = X[:, 0], U[:, 0]
    powers = _quadratic_means(lin, X, U)
    trap = np.trapezoid if hasattr(np, "trapezoid") else np.trapz  # noqa: NPY201
    expected = {k: float(trap(2 * sa * v, w)) for k, v in powers.items()}
    n = lin.n_q
    var = trap(sa[:, None] * np.abs(X) ** 2, w, axis=0)
    return SpectralResponse(
        omega=_readonly(w), acceleration_spectrum=_readonly(sa), heading_deg=float(heading_deg),
        expected_power=MappingProxyType(expected), angle_std=_readonly(np.sqrt(var[:n])),
        rate_std=_readonly(np.sqrt(var[n:])), coordinates=lin.coordinates,
    )


@dataclass(frozen=True)
class ValidityComparison:
    """Linear prediction versus the nonlinear periodic steady state.

    Attributes
    ----------
    frequency_hz
        Frequencies [Hz].
    amplitude, heading_deg
        Base displacement amplitude [m] and heading [deg].
    coordinates
        Coordinate names.
    linear_angle, nonlinear_angle
        Angle amplitudes [rad], shape ``(n_f, n_q)`` (nonlinear: half peak-to-peak).
    linear_power, nonlinear_power
        Mean ``P_pto`` [W], shape ``(n_f,)``.
    stability
        Floquet stability of each nonlinear orbit.
    """

    frequency_hz: np.ndarray
    amplitude: float
    heading_deg: float
    coordinates: tuple[str, ...]
    linear_angle: np.ndarray
    nonlinear_angle: np.ndarray
    linear_power: np.ndarray
    nonlinear_power: np.ndarray
    stability: tuple[str, ...]

    @property
    def power_error(self) -> np.ndarray:
        """Relative error of the linear mean power [-]."""
        return self.linear_power / self.nonlinear_power - 1.0

    @property
    def angle_error(self) -> np.ndarray:
        """Relative error of the linear angle amplitudes [-], shape ``(n_f, n_q)``."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return self.linear_angle / self.nonlinear_angle - 1.0


def compare_nonlinear(
    model: NumericModel,
    *,
    frequency_hz: Sequence[float] | np.ndarray,
    amplitude: float,
    heading_deg: float = 0.0,
    parameters: Mapping[str, float] | None = None,
    transient_periods: int = 30,
) -> ValidityComparison:
    """Linear frequency response against shooting-computed nonlinear periodic orbits.

    The nonlinear orbit is continued in frequency (each orbit starts from the previous
    one).  Use smooth or no Coulomb friction: the linear model drops it.

    Parameters
    ----------
    model
        Catalogue model with pivot inputs.
    frequency_hz
        Frequencies [Hz].
    amplitude
        Base displacement amplitude ``X_o`` [m].
    heading_deg
        Heading [deg].
    parameters
        Parameter overrides (both models).
    transient_periods
        Periods simulated before Newton for the first frequency.
    """
    from .floquet import periodic_orbit

    f = np.asarray(frequency_hz, dtype=float).ravel()
    fr = frequency_response(model, frequency_hz=f, heading_deg=heading_deg,
                            parameters=parameters)
    ang, pw = fr.scaled(amplitude)
    nl_ang, nl_p, stab = [], [], []
    x = None
    for i, fi in enumerate(f):
        exc = HarmonicExcitation(amplitude=amplitude, frequency_hz=float(fi),
                                 heading_deg=heading_deg)
        orb = periodic_orbit(model, parameters, excitation=exc, x_guess=x,
                             transient_periods=transient_periods if i == 0 else 3,
                             raise_on_failure=False)
        x = orb.x0
        nl_ang.append(orb.amplitudes(model.n_q))
        nl_p.append(orb.mean_outputs["P_pto"])
        stab.append(orb.stability if orb.converged else "not converged")
    return ValidityComparison(
        frequency_hz=_readonly(f), amplitude=float(amplitude), heading_deg=float(heading_deg),
        coordinates=fr.coordinates, linear_angle=_readonly(ang[:, 0, :]),
        nonlinear_angle=_readonly(np.array(nl_ang)), linear_power=_readonly(pw["P_pto"][:, 0]),
        nonlinear_power=_readonly(np.array(nl_p)), stability=tuple(stab),
    )


def plot_validity(comparisons: Sequence[ValidityComparison], *, path: str | None = None):
    """Plot linear vs nonlinear angle amplitude and mean power (and the power error).

    Parameters
    ----------
    comparisons
        Results of :func:`compare_nonlinear` (e.g. X_o = 1 mm and 10 mm).
    path
        Save the figure there (PNG) if given.

    Returns
    -------
    matplotlib.figure.Figure
    """
    import matplotlib.pyplot as plt

    fig, axs = plt.subplots(1, 3, figsize=(13, 4))
    for c in comparisons:
        lab = f"X_o={c.amplitude * 1e3:g} mm"
        for i, q in enumerate(c.coordinates):
            ln, = axs[0].plot(c.frequency_hz, np.degrees(c.linear_angle[:, i]), "--",
                              label=f"linear {q}, {lab}")
            axs[0].plot(c.frequency_hz, np.degrees(c.nonlinear_angle[:, i]), "o-", ms=3,
                        color=ln.get_color(), label=f"nonlinear {q}, {lab}")
        ln, = axs[1].semilogy(c.frequency_hz, c.linear_power, "--", label=f"linear, {lab}")
        axs[1].semilogy(c.frequency_hz, c.nonlinear_power, "o-", ms=3, color=ln.get_color(),
                        label=f"nonlinear, {lab}")
        axs[2].plot(c.frequency_hz, 100 * c.power_error, "o-", ms=3, label=lab)
    axs[2].axhspan(-1, 1, color="g", alpha=0.15, label="within 1 %")
    axs[0].set_ylabel("angle amplitude [deg]")
    axs[1].set_ylabel("mean P_pto [W]")
    axs[2].set_ylabel("linear power error [%]")
    for a in axs:
        a.set_xlabel("frequency [Hz]")
        a.grid(True, alpha=0.3)
        a.legend(fontsize=7)
    fig.suptitle("Validity of the linearised model")
    fig.tight_layout()
    if path is not None:
        from ..files import atomic_savefig

        atomic_savefig(fig, path, dpi=120)
    return fig
