"""Formatting shared by the generators: numbers as the docs print them."""
import statistics


def seeds(text):
    """'1-10' or '1,3,5' -> a list of ints."""
    out = []
    for part in text.split(","):
        a, _, b = part.partition("-")
        out += list(range(int(a), int(b or a) + 1))
    return out


def num(x, digits=2):
    """A float with `digits` decimals; '-' for None."""
    return "-" if x is None else f"{x:.{digits}f}"


def g3(x):
    """Three significant digits, as the bench tables print them; '-' for None."""
    return "-" if x is None else f"{x:.3g}"


def median_range(values, digits=2):
    """'median [min-max]' of the values that are not None; 'never' when none is."""
    v = [x for x in values if x is not None]
    if not v:
        return "never"
    med = statistics.median(v)
    return f"{med:.{digits}f} [{min(v):.{digits}f}-{max(v):.{digits}f}]"


def span(values, digits=2):
    """'min-max' of the values (one value when they are equal)."""
    v = [x for x in values if x is not None]
    if not v:
        return "-"
    lo, hi = f"{min(v):.{digits}f}", f"{max(v):.{digits}f}"
    return lo if lo == hi else f"{lo}-{hi}"


def table(header, rows):
    """A Markdown table."""
    out = ["| " + " | ".join(header) + " |", "|" + "|".join("---" for _ in header) + "|"]
    out += ["| " + " | ".join(str(c) for c in r) + " |" for r in rows]
    return "\n".join(out)
