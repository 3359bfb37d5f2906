"""Statistics shared by the study scripts (calibrate.py, crowd_study_report.py,
kinematics_study_report.py)."""
import math


def wilson(k, n, z=1.959963984540054):
    """95 % Wilson score interval of k successes in n trials."""
    if n == 0:
        return 0.0, 1.0
    p = k / n
    centre = (p + z * z / (2 * n)) / (1 + z * z / n)
    half = z / (1 + z * z / n) * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n))
    return max(0.0, centre - half), min(1.0, centre + half)
