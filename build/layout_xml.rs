//! The modelDescription of a layout, generated from the paper's (modelDescription/
//! SuspendedScreen.xml, the one source of truth): the variables of the 4 × 4's feed — its
//! elements `y_ij`, the sieve under each column `y_sieveJ`, the layers `x_layerI`, the columns'
//! places `d1`, `d2` and shares `feed_shareJ` — give way to the layout's, written at the end of
//! the list in a block of value references of their own, after the templates the 4 × 4 gives;
//! every other variable keeps its text, and the ModelStructure is renumbered to match.

use crate::layout::Layout;
use std::collections::BTreeMap;
use std::fmt::Write;

/// The first value reference of a layout's own variables.
const LAYOUT_VRS: u32 = 1000;

/// Names of the layout's variables, as the modelDescription spells them: `y_<i><j>` while both
/// indices have one digit (the 4 × 4's names), `y_<i>_<j>` otherwise.
pub fn element(layout: Layout, i: usize, j: usize) -> String {
    if layout.columns <= 9 && layout.layers <= 9 {
        format!("y_{i}{j}")
    } else {
        format!("y_{i}_{j}")
    }
}

/// What of the feed a variable of the paper's description stands for.
#[derive(Clone, Copy, PartialEq)]
enum Feed {
    Element,
    Sieve,
    Layer,
    Share,
    Place,
}

fn feed_of(name: &str) -> Option<Feed> {
    let digits = |rest: &str| !rest.is_empty() && rest.bytes().all(|b| b.is_ascii_digit());
    match name {
        "d1" | "d2" => Some(Feed::Place),
        _ if name.strip_prefix("y_sieve").is_some_and(digits) => Some(Feed::Sieve),
        _ if name.strip_prefix("x_layer").is_some_and(digits) => Some(Feed::Layer),
        _ if name.strip_prefix("feed_share").is_some_and(digits) => Some(Feed::Share),
        _ if name.strip_prefix("y_").is_some_and(digits) => Some(Feed::Element),
        _ => None,
    }
}

/// The paper's variable a layout's variable of `feed` is written after.
fn template(feed: Feed) -> &'static str {
    match feed {
        Feed::Element => "y_11",
        Feed::Sieve => "y_sieve1",
        Feed::Layer => "x_layer1",
        Feed::Share => "feed_share1",
        Feed::Place => "d1",
    }
}

/// One `<ScalarVariable>` of the description, its text and its name.
struct Block {
    text: String,
    name: String,
}

/// The text of `attribute="…"` in `text`.
fn attribute<'a>(text: &'a str, attribute: &str) -> Option<&'a str> {
    let start = text.find(&format!(" {attribute}=\""))? + attribute.len() + 3;
    Some(&text[start..start + text[start..].find('"')?])
}

fn with_attribute(text: &str, name: &str, value: &str) -> String {
    let old = attribute(text, name).expect("the template has the attribute");
    text.replacen(&format!(" {name}=\"{old}\""), &format!(" {name}=\"{value}\""), 1)
}

/// The variables between `<ModelVariables>` and `</ModelVariables>`, with the text before each.
fn blocks(variables: &str) -> Vec<(String, Block)> {
    let mut out = Vec::new();
    let mut rest = variables;
    while let Some(start) = rest.find("<ScalarVariable ") {
        let end = rest[start..].find("</ScalarVariable>").expect("a closed ScalarVariable") + start + 17;
        let text = rest[start..end].to_string();
        let name = attribute(&text, "name").expect("a named variable").to_string();
        out.push((rest[..start].to_string(), Block { text, name }));
        rest = &rest[end..];
    }
    out
}

/// A layout's variable from its template: name, value reference, description and start.
fn from_template(template: &Block, name: String, vr: u32, description: &str, start: Option<String>) -> Block {
    let mut text = with_attribute(&template.text, "name", &name);
    text = with_attribute(&text, "valueReference", &vr.to_string());
    text = with_attribute(&text, "description", description);
    if let Some(start) = start {
        text = with_attribute(&text, "start", &start);
    }
    Block { text, name }
}

/// The layout's own variables, in order, each with the name of its template.
fn layout_variables(layout: Layout) -> Vec<(Feed, String, String, Option<String>)> {
    let (c, l) = (layout.columns, layout.layers);
    let mut v = Vec::new();
    for i in 1..=l {
        let place = if i == 1 {
            " (on the sieve)"
        } else if i == l {
            " (the top)"
        } else {
            ""
        };
        v.push((
            Feed::Layer,
            format!("x_layer{i}"),
            format!("x_{i}: displacement of feed layer {i}{place} along the riddle"),
            None,
        ));
    }
    for i in 1..=l {
        for j in 1..=c {
            let name = element(layout, i, j);
            let description =
                format!("{name}: normal displacement of feed element (layer {i}, column {j}) from its resting place");
            v.push((Feed::Element, name, description, None));
        }
    }
    for j in 1..=c {
        let description = format!("y + p_{j}·alpha: normal displacement of the sieve under feed column {j}");
        v.push((Feed::Sieve, format!("y_sieve{j}"), description, None));
    }
    let description = format!(
        "riddle_length: length of the riddle the feed covers, about d0; the {c} feed columns stand at the centres of {c} equal segments of it"
    );
    v.push((Feed::Place, "riddle_length".into(), description, Some("2.4".into())));
    for j in 1..=c {
        let end = if j == 1 {
            " (at the discharge end)"
        } else if j == c {
            " (at the feed end)"
        } else {
            ""
        };
        let description = format!(
            "feed_share_{j}: the share of the feed that column {j}{end} carries, its elements each feed_share_{j}·feed_ratio·m_o/{l}; the shares must sum to 1 (checked when initialization ends)"
        );
        v.push((Feed::Share, format!("feed_share{j}"), description, Some(format!("{:?}", 1.0 / c as f64))));
    }
    v
}

/// The `Unknown` elements of one ModelStructure list: index and dependencies.
fn unknowns(list: &str) -> Vec<(usize, Vec<usize>)> {
    list.split("<Unknown ")
        .skip(1)
        .map(|u| {
            let u = format!(" {u}");
            let index = attribute(&u, "index").expect("an index").parse().expect("a number");
            let deps = attribute(&u, "dependencies").unwrap_or_default();
            (index, deps.split_whitespace().map(|d| d.parse().expect("a number")).collect())
        })
        .collect()
}

/// The section between `<tag>` and `</tag>`.
fn section<'a>(xml: &'a str, tag: &str) -> &'a str {
    let start = xml.find(&format!("<{tag}>")).expect("the section") + tag.len() + 2;
    &xml[start..xml.find(&format!("</{tag}>")).expect("the section's end")]
}

/// The modelDescription of `layout`, from the paper's.
pub fn generate(paper: &str, layout: Layout) -> String {
    if layout == Layout::PAPER {
        return paper.to_string();
    }
    let old = blocks(section(paper, "ModelVariables"));
    let templates: BTreeMap<&str, &Block> = old.iter().map(|(_, b)| (b.name.as_str(), b)).collect();
    // Old 1-based index -> new, for the variables kept; each layout variable from its template.
    let mut index = BTreeMap::new();
    let mut variables = String::new();
    let mut count = 0;
    for (k, (before, block)) in old.iter().enumerate() {
        if feed_of(&block.name).is_none() {
            count += 1;
            index.insert(k + 1, vec![count]);
            let _ = write!(variables, "{before}{}", block.text);
        }
    }
    let mut from = BTreeMap::new();
    let _ = write!(variables, "\n\n    <!-- the {} layout's own variables -->", layout.name());
    for (k, (feed, name, description, start)) in layout_variables(layout).into_iter().enumerate() {
        count += 1;
        let block = from_template(templates[template(feed)], name, LAYOUT_VRS + k as u32, &description, start);
        let _ = write!(variables, "\n    {}", block.text);
        from.insert(count, feed);
    }
    variables.push_str("\n  ");
    // Each old feed variable's index stands for the layout's of its kind in dependencies.
    for (k, (_, block)) in old.iter().enumerate() {
        if let Some(feed) = feed_of(&block.name) {
            index.insert(k + 1, from.iter().filter(|(_, f)| **f == feed).map(|(i, _)| *i).collect());
        }
    }
    let structure = structure(paper, &index, &from, &old);
    let head = &paper[..paper.find("<ModelVariables>").expect("variables") + 16];
    let tail = &paper
        [paper.find("</ModelVariables>").expect("variables")..paper.find("<ModelStructure>").expect("a structure")];
    let text = format!("{head}{variables}{tail}{structure}\n</fmiModelDescription>\n");
    rename(&text, layout)
}

/// The ModelStructure: the kept unknowns renumbered, the layout's after their templates'.
fn structure(
    paper: &str,
    index: &BTreeMap<usize, Vec<usize>>,
    from: &BTreeMap<usize, Feed>,
    old: &[(String, Block)],
) -> String {
    let position = |name: &str| old.iter().position(|(_, b)| b.name == name).map(|k| k + 1);
    let mut out = String::from("<ModelStructure>\n");
    for list in ["Outputs", "InitialUnknowns"] {
        let listed: BTreeMap<usize, Vec<usize>> = unknowns(section(paper, list)).into_iter().collect();
        let renumber = |deps: &[usize]| -> Vec<usize> {
            let mut new: Vec<usize> = deps.iter().flat_map(|d| index[d].clone()).collect();
            new.sort_unstable();
            new.dedup();
            new
        };
        let mut entries: Vec<(usize, Vec<usize>)> = Vec::new();
        for (old_index, deps) in &listed {
            if feed_of(&old[old_index - 1].1.name).is_none() {
                entries.push((index[old_index][0], renumber(deps)));
            }
        }
        for (new_index, feed) in from {
            let template_index = position(template(*feed)).expect("the template");
            if let Some(deps) = listed.get(&template_index) {
                entries.push((*new_index, renumber(deps)));
            }
        }
        let _ = writeln!(out, "    <{list}>");
        for (i, deps) in entries {
            let deps: Vec<String> = deps.iter().map(usize::to_string).collect();
            let _ = writeln!(out, "      <Unknown index=\"{i}\" dependencies=\"{}\"/>", deps.join(" "));
        }
        let _ = writeln!(out, "    </{list}>");
    }
    out.push_str("  </ModelStructure>");
    out
}

/// The layout's name and counts where the paper's description names its own.
fn rename(text: &str, layout: Layout) -> String {
    let (c, l) = (layout.columns, layout.layers);
    text.replacen("modelName=\"SuspendedScreen\"", &format!("modelName=\"SuspendedScreen_{}\"", layout.name()), 1)
        .replacen(
            "modelIdentifier=\"SuspendedScreen\"",
            &format!("modelIdentifier=\"SuspendedScreen_{}\"", layout.name()),
            1,
        )
        .replace("four feed layers of four columns", &format!("{l} feed layers of {c} columns"))
        .replace("four columns", &format!("{c} columns"))
        .replace("four layers", &format!("{l} layers"))
        .replace("each column's four layers", &format!("each column's {l} layers"))
}
