"""The screen's start values in the paper's cases (docs/model.md, "Parameters"): the unbalance m_n
and the feed, the 20 kg unbalance's central inertia, and the "increased resistance" of Table 3."""

J_CN = {20.0: 0.15}  # kg·m², where it is not the FMU's default (the 11 kg unbalance's)
M_R_INCREASED = {11.0: 0.2, 20.0: 0.3}  # N·m


def screen_start(m_n, feed):
    """The screen FMU's start values of the case m_n (kg), feed (feed mass / m_o)."""
    start = {"m_n": float(m_n), "feed_ratio": float(feed)}
    if float(m_n) in J_CN:
        start["J_cn"] = J_CN[float(m_n)]
    return start
