"""The case collector: classifies each case (ordinary, reference defect, beyond the
reference, error), checks it, and numbers it."""

from .common import ERROR_CATEGORIES, FILE_TOL, FLAGS, FUNCTIONS, GenerationError
from .exact import exact
from .float64 import independent
from .jsonio import (all_finite, decode_nonfinite, encode_nonfinite, input_json, scaled,
                     violation)
from .reference import SIGNATURES, call_ref_all, call_ref_recorded


class Suite:
    def __init__(self):
        self.cases = {fn: [] for fn in FUNCTIONS}
        self.dropped = {fn: 0 for fn in FUNCTIONS}
        self.unstable_count = {fn: 0 for fn in FUNCTIONS}

    def _check_inputs(self, fn, inputs):
        if list(inputs) != SIGNATURES[fn]:
            raise GenerationError(f"{fn}: inputs {list(inputs)} != {SIGNATURES[fn]}")

    def _append(self, fn, case, flags):
        for f in flags:
            if f not in FLAGS:
                raise GenerationError(f"{fn}: unknown flag {f}")
        case["id"] = len(self.cases[fn]) + 1
        ordered = {"id": case.pop("id"), "comment": case.pop("comment"),
                   "flags": case.pop("flags"), "input": case.pop("input")}
        ordered.update(case)
        self.cases[fn].append(ordered)

    def add(self, fn, comment, flags, inputs, tol=None, mode="ref", expected=None,
            must_differ=True):
        """An ordinary case (mode "ref"), a case that must be a reference defect ("defect")
        or a case classified by comparing the reference with the exact value ("auto").
        ``expected``, if given, replaces exact() as the exact value of a "defect" case.
        Mode "beyond": ``expected`` (required) follows a decision of docs/SPEC.md; see
        beyond().

        The reference is evaluated under every kernel (oracle.py): the canonical answer is
        the one written, and the case is kept only if every kernel's answer gets the same
        classification (and, for an ordinary case, agrees with the canonical one within 1%
        of the tolerance); otherwise it is dropped as unstable (see unstable())."""
        inputs = {k: input_json(k, v) for k, v in inputs.items()}
        self._check_inputs(fn, inputs)
        flags = list(flags)
        if mode == "beyond":
            self.beyond(fn, comment, flags, inputs, expected, must_differ)
            return
        tol_used = tol or FILE_TOL
        ex = exact(fn, inputs) if expected is None else expected
        refs = call_ref_all(fn, inputs)
        ref = refs[0]
        if ex is None:
            if mode != "ref":
                raise GenerationError(f"{fn}: no exact value for a {mode} case ({comment})")
            if any(r is None or not all_finite(r) for r in refs):
                if ref is None or not all_finite(ref):
                    raise GenerationError(
                        f"{fn}: reference failed on an ordinary case ({comment})")
                self.unstable(fn)
                return
            if any(violation(r, ref, scaled(tol_used, 0.01)) > 0 for r in refs[1:]):
                self.unstable(fn)
                return
            alt = independent(fn, inputs)
            if alt is not None and violation(ref, alt, scaled(tol_used, 0.01)) > 0:
                raise GenerationError(
                    f"{fn}: the reference and the independent implementation differ by more "
                    f"than 1% of the tolerance ({comment})")
            expected, defect = ref, False
        else:
            # Clearly wrong: off by more than twice the tolerance. Clearly right: within 1%
            # of it. In between a correct implementation could fail either way, so such a
            # case is not kept; nor is one that another kernel would classify otherwise.
            kinds = {self._classify(r, ex, tol_used) for r in refs}
            kind = self._classify(ref, ex, tol_used)
            if mode == "ref" and kind != "right":
                raise GenerationError(
                    f"{fn}: reference differs from the exact value on an ordinary case "
                    f"({comment}): ref={ref} exact={ex}")
            if mode == "defect" and kind != "wrong":
                raise GenerationError(
                    f"{fn}: reference is not clearly off on a defect case ({comment})")
            if mode == "auto" and kind == "between":
                self.drop(fn)
                return
            if len(kinds) > 1 or (kind == "right" and any(
                    violation(r, ref, scaled(tol_used, 0.01)) > 0 for r in refs[1:])):
                self.unstable(fn)
                return
            defect = kind == "wrong"
            expected = ex if defect else ref
        case = {"comment": comment, "input": inputs}
        if defect:
            flags = ["reference_defect"] + [f for f in flags if f not in ("random", "robot")]
            case["expected"] = expected
            case["reference_output"] = call_ref_recorded(fn, inputs)
        else:
            case["expected"] = expected
        if not all_finite(case["expected"]):
            raise GenerationError(f"{fn}: non-finite expected ({comment})")
        if tol is not None:
            case["tolerance"] = dict(tol)
        case["flags"] = self._nonfinite_flag(fn, comment, flags, inputs)
        self._append(fn, case, case["flags"])

    @staticmethod
    def _classify(ref, ex, tol):
        """"wrong" (raised, non-finite or off by more than twice tol), "right" (within 1%
        of tol) or "between"."""
        if ref is None or not all_finite(ref) or violation(ref, ex, scaled(tol, 2.0)) > 0:
            return "wrong"
        if violation(ref, ex, scaled(tol, 0.01)) <= 0:
            return "right"
        return "between"

    @staticmethod
    def _nonfinite_flag(fn, comment, flags, inputs):
        """Adds "non_finite" when the input holds NaN/±inf; refuses it otherwise."""
        held = not all_finite(decode_nonfinite(inputs))
        if held and "non_finite" not in flags:
            flags = flags + ["non_finite"]
        if not held and "non_finite" in flags:
            raise GenerationError(f"{fn}: non_finite flag on a finite input ({comment})")
        return flags

    def beyond(self, fn, comment, flags, inputs, expected, must_differ=True, tol=None):
        """A case whose expected value follows a decision of docs/SPEC.md §6 (computed by
        the caller, independently of any implementation). Where the reference clearly
        differs (off by more than twice the tolerance, or raising) the case is flagged
        beyond_reference and records the reference's output; where the reference agrees
        within 1% of the tolerance it is an ordinary case (an error if must_differ); in
        between generation stops."""
        if expected is None:
            raise GenerationError(f"{fn}: a beyond case needs an expected value ({comment})")
        tol_used = tol or FILE_TOL
        verdicts = set()
        for ref in call_ref_all(fn, inputs):
            if ref is None:
                verdicts.add((True, False))
            else:
                verdicts.add((violation(ref, expected, scaled(tol_used, 2.0)) > 0,
                              violation(ref, expected, scaled(tol_used, 0.01)) <= 0))
        if len(verdicts) > 1:
            self.unstable(fn)
            return
        differs, agrees = verdicts.pop()
        if not (differs or agrees):
            raise GenerationError(f"{fn}: the reference is neither clearly off nor clearly "
                                  f"right on a beyond case ({comment})")
        if agrees and must_differ:
            raise GenerationError(f"{fn}: the reference agrees on a beyond case ({comment})")
        case = {"comment": comment, "input": inputs,
                "expected": encode_nonfinite(expected)}
        if differs:
            flags = ["beyond_reference"] + [f for f in flags if f not in ("random", "robot")]
            case["reference_output"] = call_ref_recorded(fn, inputs)
        if not all_finite(expected) and not all_finite(decode_nonfinite(inputs)):
            pass  # NaN/±inf out because NaN/±inf came in (SPEC §6 rule 6)
        elif not all_finite(expected):
            raise GenerationError(f"{fn}: non-finite expected for a finite input ({comment})")
        if tol is not None:
            case["tolerance"] = dict(tol)
        case["flags"] = self._nonfinite_flag(fn, comment, flags, inputs)
        self._append(fn, case, case["flags"])

    def error(self, fn, comment, category, inputs, flags=(), defect=False, beyond=False):
        inputs = {k: input_json(k, v) for k, v in inputs.items()}
        self._check_inputs(fn, inputs)
        if category not in ERROR_CATEGORIES:
            raise GenerationError(category)
        flags = ["error"] + list(flags)
        case = {"comment": comment, "input": inputs, "expected_error": category}
        if defect:
            rec = call_ref_recorded(fn, inputs)
            if "raised" not in rec and all_finite(rec):
                raise GenerationError(f"{fn}: reference did not fail on defect case {comment}")
            if any(r is not None and all_finite(r) for r in call_ref_all(fn, inputs)):
                self.unstable(fn)
                return
            flags = ["reference_defect"] + flags
            case["reference_output"] = rec
        elif beyond:
            # The SPEC rejects an input the reference accepts: record what it returns. An
            # input the reference also rejects (it raises) is an ordinary error case; one it
            # rejects under some kernels only is not kept.
            raised = {r is None for r in call_ref_all(fn, inputs)}
            if len(raised) > 1:
                self.unstable(fn)
                return
            rec = call_ref_recorded(fn, inputs)
            if "raised" not in rec:
                flags = ["beyond_reference"] + flags
                case["reference_output"] = rec
        case["flags"] = self._nonfinite_flag(fn, comment, flags, inputs)
        self._append(fn, case, case["flags"])

    def drop(self, fn):
        """A case not kept: the reference neither clearly right nor clearly wrong, or an
        iterative case that hinges on rounding (the stability filters)."""
        self.dropped[fn] += 1

    def unstable(self, fn):
        """A case not kept because the reference's answer is classified differently, or
        differs by more than 1% of the tolerance, under another kernel (kernels.py): on
        another processor the generator would decide otherwise."""
        self.dropped[fn] += 1
        self.unstable_count[fn] += 1
