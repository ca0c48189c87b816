"""The screen's start values in the paper's cases (docs/model.md, "Parameters"): the unbalance m_n
and the feed (the unbalance's central inertia J_cn follows m_n in the FMU), and the "increased
resistance" of Table 3."""

M_R_INCREASED = {11.0: 0.2, 20.0: 0.3}  # N·m


def screen_start(m_n, feed):
    """The screen FMU's start values of the case m_n (kg), feed (feed mass / m_o)."""
    return {"m_n": float(m_n), "feed_ratio": float(feed)}
