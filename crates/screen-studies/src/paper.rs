//! The numbers the paper reports, case by case: its steady table and Tables 1–3, read from
//! `data/paper.csv` (one row per case, SI units, an empty field where the paper gives none).

use screen_model::Params;

const CSV: &str = include_str!("../../../data/paper.csv");

/// One case of the paper and what it reports for it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Case {
    /// `m_n`: the unbalanced mass, kg (11: throw 3.2, 20: throw 5.4).
    pub m_n: f64,
    /// Feed mass as a fraction of `m_o`; 0.001 stands for "no feed".
    pub feed: f64,
    /// Steady amplitudes `A_x`, `A_y`, m.
    pub a_x: f64,
    pub a_y: f64,
    /// Steady transport velocity, m/s; none without feed.
    pub v: Option<f64>,
    /// Start-up maxima of `|x − x0|`, `|y − y0|` (m) and `|alpha − alpha0|` (rad).
    pub start_up: [f64; 3],
    /// The same during coasting.
    pub coasting: [f64; 3],
    /// Coasting time from switch-off to the first reversal, s.
    pub t_coast: f64,
    /// Minimal constant moment of the first half-turn with the increased resistance, N·m.
    pub m_half_turn: f64,
}

impl Case {
    /// The paper's machine of this case: its unbalance and feed on the model's defaults.
    pub fn params(&self) -> Params {
        Params { feed_ratio: self.feed, ..machine(self.m_n) }
    }
}

/// The paper's machine with the unbalance `m_n`: throw 3.2 (11 kg) or throw 5.4 (20 kg).
pub fn machine(m_n: f64) -> Params {
    if m_n > 15.0 {
        Params::throw_5_4()
    } else {
        Params::throw_3_2()
    }
}

/// Every case of `data/paper.csv`, in its order.
pub fn cases() -> Vec<Case> {
    parse(CSV).unwrap_or_else(|e| panic!("data/paper.csv: {e}"))
}

fn parse(csv: &str) -> Result<Vec<Case>, String> {
    let mut lines = csv.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<&str> = lines.next().ok_or("no header")?.split(',').map(str::trim).collect();
    lines
        .enumerate()
        .map(|(row, line)| {
            let fields: Vec<&str> = line.split(',').map(str::trim).collect();
            let optional = |name: &str| -> Result<Option<f64>, String> {
                let column = header.iter().position(|&h| h == name).ok_or(format!("no column {name}"))?;
                match fields.get(column).copied().unwrap_or("") {
                    "" => Ok(None),
                    text => text.parse().map(Some).map_err(|_| format!("row {}: {name} = {text:?}", row + 1)),
                }
            };
            let value = |name: &str| optional(name)?.ok_or(format!("row {}: {name} is empty", row + 1));
            Ok(Case {
                m_n: value("m_n")?,
                feed: value("feed")?,
                a_x: value("A_x")?,
                a_y: value("A_y")?,
                v: optional("v")?,
                start_up: [value("x_start")?, value("y_start")?, value("alpha_start")?],
                coasting: [value("x_coast")?, value("y_coast")?, value("alpha_coast")?],
                t_coast: value("t_coast")?,
                m_half_turn: value("M_half_turn")?,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_table_holds_the_ten_cases_of_both_machines() {
        let cases = cases();
        assert_eq!(cases.len(), 10);
        for m_n in [11.0, 20.0] {
            let feeds: Vec<f64> = cases.iter().filter(|c| c.m_n == m_n).map(|c| c.feed).collect();
            assert_eq!(feeds, [0.001, 0.1, 0.2, 0.3, 0.4], "m_n {m_n}");
        }
        // The paper gives no transport velocity without feed, and one with it.
        assert!(cases.iter().all(|c| c.v.is_none() == (c.feed == 0.001)));
        assert_eq!(cases[5].params().m_n, 20.0);
    }

    #[test]
    fn a_bad_field_is_named() {
        let header = "m_n,feed,A_x,A_y,v,x_start,y_start,alpha_start,x_coast,y_coast,alpha_coast,t_coast,M_half_turn";
        let e = parse(&format!("{header}\n11,0.1,0.0027,x,,1,1,1,1,1,1,1,1\n")).unwrap_err();
        assert!(e.contains("A_y"), "{e}");
        let e = parse(&format!("{header}\n11,0.1,0.0027,0.0027,,1,1,1,1,1,1,,1\n")).unwrap_err();
        assert!(e.contains("t_coast"), "{e}");
    }
}
