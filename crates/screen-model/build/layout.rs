//! The feed's layout, C columns × L layers, chosen per build by the environment variable
//! `SCREEN_LAYOUT` (`CxL`, default `4x4`, the paper's). Shared by the build scripts of the core
//! (which sizes the state from it) and of the SuspendedScreen FMU (which generates its
//! modelDescription from it), so that both read one layout.

/// The environment variable that names the layout.
pub const VARIABLE: &str = "SCREEN_LAYOUT";
/// The columns and the layers a build accepts.
pub const COLUMNS: std::ops::RangeInclusive<usize> = 1..=16;
pub const LAYERS: std::ops::RangeInclusive<usize> = 1..=8;

/// A layout: `columns` along the riddle, `layers` stacked normal to it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    pub columns: usize,
    pub layers: usize,
}

impl Layout {
    /// The paper's layout, whose FMU keeps the first release's interface.
    pub const PAPER: Layout = Layout { columns: 4, layers: 4 };

    /// Reads `CxL` (`4x4`, `16x8`); the message names the text and the ranges.
    pub fn parse(text: &str) -> Result<Layout, String> {
        let bad = || {
            format!(
                "{VARIABLE}={text:?} is not a layout CxL with {} <= C <= {} columns and {} <= L <= {} layers",
                COLUMNS.start(),
                COLUMNS.end(),
                LAYERS.start(),
                LAYERS.end()
            )
        };
        let (c, l) = text.split_once('x').ok_or_else(bad)?;
        let (columns, layers) = (c.parse().map_err(|_| bad())?, l.parse().map_err(|_| bad())?);
        if !COLUMNS.contains(&columns) || !LAYERS.contains(&layers) {
            return Err(bad());
        }
        Ok(Layout { columns, layers })
    }

    /// The layout this build is for: `SCREEN_LAYOUT` or the paper's.
    pub fn of_build() -> Result<Layout, String> {
        println!("cargo:rerun-if-env-changed={VARIABLE}");
        match std::env::var(VARIABLE) {
            Ok(text) => Layout::parse(&text),
            Err(std::env::VarError::NotPresent) => Ok(Layout::PAPER),
            Err(e) => Err(format!("{VARIABLE}: {e}")),
        }
    }

    /// `CxL`, as the FMU's name carries it.
    pub fn name(&self) -> String {
        format!("{}x{}", self.columns, self.layers)
    }
}
