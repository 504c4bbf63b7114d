"""Identification of a model from measured motion (issue 22).

- :mod:`.data` - measured records (arrays, CSV, netCDF), resampling and their checks;
- :mod:`.shooting` - RK4 with forward sensitivities over shooting intervals (CasADi);
- :mod:`.nlp` - the least-squares problem handed to IPOPT (Gauss-Newton Hessian);
- :mod:`.fit` - the fit: start, weights, IPOPT, Gauss-Newton polish;
- :mod:`.uncertainty` - Gauss-Newton covariance, Fisher rank/condition, null directions,
  residual whiteness;
- :mod:`.result` - the :class:`FitResult`;
- :mod:`.plots` - residuals, their autocorrelation and spectra (imported on use).

See ``docs/identification.md``.
"""

from __future__ import annotations

from .data import MeasuredRecord, read_record, resample, write_csv
from .fit import fit
from .result import FitResult

__all__ = ["FitResult", "MeasuredRecord", "fit", "read_record", "resample", "write_csv"]
