//! Graph files named by `graph.file`: the network G of paper Sec. 2 as a CSV
//! edge list or a GraphML file, for networks that come from NetworkX,
//! igraph or MATLAB.
//!
//! - `.csv`: a header row naming the columns `i` and `j` (or `source` and
//!   `target`) and optionally `weight`, in any order and case (other columns
//!   are ignored); then one edge per row, agents as 1-based integers (or
//!   0-based with `graph.first_id = 0`). The file has as many agents as the
//!   largest agent named.
//! - `.graphml`: the nodes of the first `<graph>` are agents 1, 2, ... in
//!   the order they appear in the file; its edges are undirected (their
//!   direction is ignored), and an edge's `<data>` for the key whose
//!   `attr.name` is `weight` (or that key's `<default>`) is its weight.
//!   Node keys named `x` and `y`, when every node has both (its own
//!   `<data>` or the key's `<default>`), place the agents for drawings of
//!   the network; they play no part in the game.
//!
//! The reader checks what is local to the file (syntax, agent numbers,
//! weights, at most [`MAX_EDGES`] edges) and reports the line; the graph
//! itself (self-loops, repeated edges, connectivity) is checked with the
//! rest of the network, which names the line of the edge at fault.

use std::collections::HashMap;
use std::path::Path;

use crate::graph::{MAX_AGENTS, MAX_EDGES};
use crate::input::io_reason;

/// The network of a graph file.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct GraphFile {
    /// The number of agents: the nodes of a GraphML file, the largest agent
    /// of a CSV file.
    pub n: usize,
    /// Whether `n` counts the nodes declared (GraphML), so that `graph.n`
    /// must agree with it.
    pub declares_nodes: bool,
    /// The edges, 0-based, in file order.
    pub edges: Vec<(usize, usize)>,
    /// One weight per edge, when the file gives weights.
    pub weights: Option<Vec<f64>>,
    /// The line of each edge in the file.
    pub lines: Vec<usize>,
    /// Each agent's (x, y), when the file gives both for every node.
    pub positions: Option<Vec<(f64, f64)>>,
}

/// What is wrong with a graph file, and on which line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct FileError {
    pub line: Option<usize>,
    pub message: String,
}

type Res<T> = Result<T, FileError>;

fn at(line: usize, message: String) -> FileError {
    FileError { line: Some(line), message }
}

fn whole(message: String) -> FileError {
    FileError { line: None, message }
}

/// The formats, by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Format {
    Csv,
    GraphMl,
}

impl Format {
    /// The format of `path`, from its extension (any case).
    pub fn of(path: &Path) -> Option<Format> {
        let ext = path.extension()?.to_str()?.to_ascii_lowercase();
        match ext.as_str() {
            "csv" => Some(Format::Csv),
            "graphml" => Some(Format::GraphMl),
            _ => None,
        }
    }
}

/// Reads the graph file at `path` in `format`; the agents of a CSV file
/// are numbered from `first` (0 or 1).
pub(crate) fn read(path: &Path, format: Format, first: u64) -> Res<GraphFile> {
    let text = std::fs::read_to_string(path).map_err(|e| whole(format!("cannot read the file: {}", io_reason(&e))))?;
    match format {
        Format::Csv => read_csv(&text, first),
        Format::GraphMl => read_graphml(&text),
    }
}

/// An agent number as written, counted from `first` (0 or 1), returned
/// 0-based.
fn agent(text: &str, line: usize, what: &str, first: u64) -> Res<usize> {
    let bad = || {
        let hint = if first == 1 { "; set `graph.first_id` = 0 for a file numbered from 0" } else { "" };
        at(line, format!("{what} \"{text}\" must be an integer >= {first} (agents are numbered from {first}{hint})"))
    };
    let a = text.parse::<u64>().ok().filter(|&a| a >= first).ok_or_else(bad)? + 1 - first;
    if a > MAX_AGENTS as u64 {
        return Err(at(
            line,
            format!(
                "{what} {a} is too large: a connected graph with at most {MAX_EDGES} edges has at most {MAX_AGENTS} \
                 agents"
            ),
        ));
    }
    usize::try_from(a - 1).map_err(|_| bad())
}

/// An edge weight as written: a finite number > 0.
fn weight(text: &str, line: usize) -> Res<f64> {
    match text.trim().parse::<f64>() {
        Ok(w) if w.is_finite() && w > 0.0 => Ok(w + 0.0),
        _ => Err(at(line, format!("weight \"{}\" must be a finite number > 0", text.trim()))),
    }
}

fn too_many_edges(line: usize) -> FileError {
    at(line, format!("more than {MAX_EDGES} edges; at most {MAX_EDGES} are supported, use a smaller network"))
}

fn no_edges() -> FileError {
    whole("the file has no edges; a game needs at least one edge".to_string())
}

/// A CSV edge list whose agents are numbered from `first` (0 or 1).
pub(crate) fn read_csv(text: &str, first: u64) -> Res<GraphFile> {
    let text = text.strip_prefix('\u{feff}').unwrap_or(text);
    let mut reader = csv::ReaderBuilder::new().trim(csv::Trim::All).from_reader(text.as_bytes());
    let header = reader.headers().map_err(|e| csv_error(&e))?.clone();
    let column = |names: &[&str]| header.iter().position(|h| names.iter().any(|n| h.eq_ignore_ascii_case(n)));
    let (Some(ci), Some(cj)) = (column(&["i", "source"]), column(&["j", "target"])) else {
        let found: Vec<&str> = header.iter().collect();
        return Err(at(
            1,
            format!(
                "the header row must name the columns i and j (or source and target), and optionally weight; \
                 found {}",
                if found.iter().all(|f| f.is_empty()) { "nothing".to_string() } else { found.join(", ") }
            ),
        ));
    };
    let cw = column(&["weight"]);
    let (mut edges, mut weights, mut lines, mut n) = (Vec::new(), Vec::new(), Vec::new(), 0);
    for record in reader.records() {
        let record = record.map_err(|e| csv_error(&e))?;
        let line = record.position().and_then(|p| usize::try_from(p.line()).ok()).unwrap_or(0);
        if edges.len() == MAX_EDGES {
            return Err(too_many_edges(line));
        }
        let field = |c: usize| record.get(c).unwrap_or("");
        let i = agent(field(ci), line, &format!("agent {}", header.get(ci).unwrap_or("i")), first)?;
        let j = agent(field(cj), line, &format!("agent {}", header.get(cj).unwrap_or("j")), first)?;
        if let Some(cw) = cw {
            weights.push(weight(field(cw), line)?);
        }
        n = n.max(i + 1).max(j + 1);
        edges.push((i, j));
        lines.push(line);
    }
    if edges.is_empty() {
        return Err(no_edges());
    }
    Ok(GraphFile { n, declares_nodes: false, edges, weights: cw.map(|_| weights), lines, positions: None })
}

fn csv_error(e: &csv::Error) -> FileError {
    let line = e.position().and_then(|p| usize::try_from(p.line()).ok());
    let message = match e.kind() {
        csv::ErrorKind::UnequalLengths { expected_len, len, .. } => {
            format!("this row has {len} fields but the header row has {expected_len}")
        }
        _ => format!("not a valid CSV file: {e}"),
    };
    FileError { line, message }
}

/// The child elements of `parent` named `name` (any namespace).
fn elements<'a, 'i>(
    parent: roxmltree::Node<'a, 'i>,
    name: &'static str,
) -> impl Iterator<Item = roxmltree::Node<'a, 'i>> {
    parent.children().filter(move |c| c.is_element() && c.tag_name().name() == name)
}

/// A GraphML file.
pub(crate) fn read_graphml(text: &str) -> Res<GraphFile> {
    let doc = roxmltree::Document::parse(text).map_err(|e| whole(format!("not valid XML: {e}")))?;
    let line_of = |node: roxmltree::Node<'_, '_>| usize::try_from(doc.text_pos_at(node.range().start).row).unwrap_or(0);
    let root = doc.root_element();
    if root.tag_name().name() != "graphml" {
        return Err(at(
            line_of(root),
            format!("not a GraphML file: the root element is <{}>, not <graphml>", root.tag_name().name()),
        ));
    }
    // The key of edge weights, and its default.
    let mut weight_key: Option<(&str, Option<f64>)> = None;
    for key in elements(root, "key") {
        let for_edges = key.attribute("for").is_none_or(|f| f == "edge" || f == "all");
        if key.attribute("attr.name") == Some("weight") && for_edges {
            let id = key.attribute("id").ok_or_else(|| at(line_of(key), "a <key> has no id".to_string()))?;
            let default = match elements(key, "default").next() {
                Some(d) => Some(weight(d.text().unwrap_or(""), line_of(d))?),
                None => None,
            };
            weight_key = Some((id, default));
        }
    }
    let graph = elements(root, "graph").next().ok_or_else(|| whole("the file has no <graph> element".to_string()))?;
    let coordinate_keys = [node_key(root, "x", line_of)?, node_key(root, "y", line_of)?];
    let mut positions: Option<Vec<(f64, f64)>> = coordinate_keys.iter().all(Option::is_some).then(Vec::new);
    let mut nodes: HashMap<&str, usize> = HashMap::new();
    for node in elements(graph, "node") {
        let line = line_of(node);
        let id = node.attribute("id").ok_or_else(|| at(line, "a <node> has no id".to_string()))?;
        if nodes.len() == MAX_AGENTS {
            return Err(at(
                line,
                format!(
                    "more than {MAX_AGENTS} nodes: a connected graph with at most {MAX_EDGES} edges has at most \
                     {MAX_AGENTS} agents"
                ),
            ));
        }
        if nodes.contains_key(id) {
            return Err(at(line, format!("node \"{id}\" is declared twice")));
        }
        nodes.insert(id, nodes.len());
        if let (Some(points), [Some(x), Some(y)]) = (positions.as_mut(), &coordinate_keys) {
            match (coordinate(node, "x", x, line_of)?, coordinate(node, "y", y, line_of)?) {
                (Some(x), Some(y)) => points.push((x, y)),
                _ => positions = None,
            }
        }
    }
    let (mut edges, mut weights, mut lines) = (Vec::new(), Vec::new(), Vec::new());
    for edge in elements(graph, "edge") {
        let line = line_of(edge);
        if edges.len() == MAX_EDGES {
            return Err(too_many_edges(line));
        }
        let end = |name: &str| {
            let id = edge.attribute(name).ok_or_else(|| at(line, format!("an <edge> has no {name}")))?;
            nodes
                .get(id)
                .copied()
                .ok_or_else(|| at(line, format!("the {name} \"{id}\" of this <edge> is not a <node>")))
        };
        edges.push((end("source")?, end("target")?));
        lines.push(line);
        if let Some((id, default)) = weight_key {
            let data = elements(edge, "data").find(|d| d.attribute("key") == Some(id));
            let w = match (data, default) {
                (Some(d), _) => weight(d.text().unwrap_or(""), line_of(d))?,
                (None, Some(w)) => w,
                (None, None) => {
                    return Err(at(
                        line,
                        format!(
                            "this <edge> has no weight (no <data key=\"{id}\">, and the key has no <default>); give \
                             every edge a weight"
                        ),
                    ));
                }
            };
            weights.push(w);
        }
    }
    if edges.is_empty() {
        return Err(no_edges());
    }
    Ok(GraphFile {
        n: nodes.len(),
        declares_nodes: true,
        edges,
        weights: weight_key.map(|_| weights),
        lines,
        positions: positions.filter(|p| p.len() == nodes.len()),
    })
}

/// A node key of a GraphML file: its id and its default.
type NodeKey<'a> = (&'a str, Option<f64>);

/// The key for nodes whose `attr.name` is `name`, if the file declares one.
fn node_key<'a>(
    root: roxmltree::Node<'a, '_>,
    name: &str,
    line_of: impl Fn(roxmltree::Node<'_, '_>) -> usize,
) -> Res<Option<NodeKey<'a>>> {
    for key in elements(root, "key") {
        let for_nodes = key.attribute("for").is_none_or(|f| f == "node" || f == "all");
        if key.attribute("attr.name") == Some(name) && for_nodes {
            let id = key.attribute("id").ok_or_else(|| at(line_of(key), "a <key> has no id".to_string()))?;
            let default = match elements(key, "default").next() {
                Some(d) => Some(number(d.text().unwrap_or(""), name, line_of(d))?),
                None => None,
            };
            return Ok(Some((id, default)));
        }
    }
    Ok(None)
}

/// The coordinate `name` of `node`: its `<data>`, else the key's default.
fn coordinate(
    node: roxmltree::Node<'_, '_>,
    name: &str,
    (id, default): &NodeKey<'_>,
    line_of: impl Fn(roxmltree::Node<'_, '_>) -> usize,
) -> Res<Option<f64>> {
    match elements(node, "data").find(|d| d.attribute("key") == Some(*id)) {
        Some(d) => number(d.text().unwrap_or(""), name, line_of(d)).map(Some),
        None => Ok(*default),
    }
}

/// A coordinate as written: a finite number.
fn number(text: &str, name: &str, line: usize) -> Res<f64> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v + 0.0),
        _ => Err(at(line, format!("coordinate {name} \"{}\" must be a finite number", text.trim()))),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_columns_by_name_in_any_order() {
        let g = read_csv("j,weight,i,label\n2,0.1,1,a\n3, 0.25 ,2,b\n", 1).unwrap();
        assert_eq!(g.edges, [(0, 1), (1, 2)]);
        assert_eq!(g.weights, Some(vec![0.1, 0.25]));
        assert_eq!((g.n, g.lines.as_slice()), (3, &[2, 3][..]));
        let g = read_csv("\u{feff}Source,Target\n1,4\n4,2\n", 1).unwrap();
        assert_eq!((g.n, g.weights), (4, None));
    }

    #[test]
    fn csv_problems_give_the_line() {
        let e = |text: &str| read_csv(text, 1).unwrap_err();
        assert_eq!(e("a,b\n1,2\n").line, Some(1));
        assert!(e("a,b\n1,2\n").message.contains("found a, b"));
        assert_eq!(
            e("i,j\n1,2\n2,x\n"),
            at(
                3,
                "agent j \"x\" must be an integer >= 1 (agents are numbered from 1; set `graph.first_id` = 0 for a \
                 file numbered from 0)"
                    .into()
            )
        );
        assert!(e("i,j\n0,2\n").message.starts_with("agent i \"0\" must be an integer >= 1"));
        assert!(e("i,j\n0,2\n").message.contains("set `graph.first_id` = 0"));
        assert!(e("i,j\n1,1026\n").message.contains("agent j 1026 is too large"));
        assert_eq!(e("i,j,weight\n1,2,0.1\n2,3,-1\n"), at(3, "weight \"-1\" must be a finite number > 0".into()));
        assert_eq!(e("i,j\n1,2\n2,3,4\n").line, Some(3));
        assert!(e("i,j\n1,2\n2,3,4\n").message.contains("3 fields but the header row has 2"));
        assert_eq!(e("i,j\n").message, "the file has no edges; a game needs at least one edge");
        let rows = (1..=1025).map(|k| format!("{k},{}\n", k + 1)).collect::<Vec<_>>().concat();
        assert_eq!(e(&format!("i,j\n{rows}")).line, Some(1026));
    }

    #[test]
    fn csv_numbered_from_0_reads_as_agents_from_1() {
        // As `networkx.to_pandas_edgelist(G).to_csv()` writes it: an index column, then source and target.
        let g = read_csv(",source,target,weight\n0,0,1,0.1\n1,1,2,0.2\n2,2,0,0.3\n", 0).unwrap();
        assert_eq!((g.n, g.edges.as_slice()), (3, &[(0, 1), (1, 2), (2, 0)][..]));
        assert_eq!(g.weights, Some(vec![0.1, 0.2, 0.3]));
        let e = read_csv("i,j\n0,-1\n", 0).unwrap_err();
        assert_eq!(e, at(2, "agent j \"-1\" must be an integer >= 0 (agents are numbered from 0)".into()));
        assert_eq!(read_csv("i,j\n1,2\n", 0).unwrap().n, 3, "numbered from 0, agent 2 is the third");
    }

    const NETWORKX: &str = r#"<?xml version='1.0' encoding='utf-8'?>
<graphml xmlns="http://graphml.graphdrawing.org/xmlns" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance">
  <key id="d1" for="node" attr.name="weight" attr.type="double"/>
  <key id="d0" for="edge" attr.name="weight" attr.type="double"/>
  <graph edgedefault="undirected">
    <node id="a"/>
    <node id="c"/>
    <node id="b"/>
    <edge source="a" target="b">
      <data key="d0">0.2</data>
    </edge>
    <edge source="c" target="b">
      <data key="d0">0.3</data>
    </edge>
  </graph>
</graphml>
"#;

    #[test]
    fn graphml_nodes_in_file_order_and_edge_weights() {
        let g = read_graphml(NETWORKX).unwrap();
        assert_eq!((g.n, g.declares_nodes), (3, true));
        assert_eq!(g.edges, [(0, 2), (1, 2)]);
        assert_eq!(g.weights, Some(vec![0.2, 0.3]));
        assert_eq!(g.lines, [9, 12]);
        let plain =
            NETWORKX.replace("attr.name=\"weight\" attr.type=\"double\"/>\n  <graph", "attr.name=\"w\"/>\n  <graph");
        assert_eq!(read_graphml(&plain).unwrap().weights, None);
        let defaulted = NETWORKX
            .replace("attr.type=\"double\"/>\n  <graph", "attr.type=\"double\"><default>0.05</default></key>\n  <graph")
            .replace("<data key=\"d0\">0.3</data>", "");
        assert_eq!(read_graphml(&defaulted).unwrap().weights, Some(vec![0.2, 0.05]));
    }

    #[test]
    fn graphml_node_coordinates_when_every_node_has_them() {
        let keys = "<key id=\"d0\" for=\"edge\" attr.name=\"weight\" attr.type=\"double\"/>";
        let with_xy = NETWORKX
            .replace(
                keys,
                &format!(
                    "{keys}\n  <key id=\"kx\" for=\"node\" attr.name=\"x\"/>\n  <key id=\"ky\" for=\"node\" \
                     attr.name=\"y\"><default>2</default></key>"
                ),
            )
            .replace("<node id=\"a\"/>", "<node id=\"a\"><data key=\"kx\">1.5</data><data key=\"ky\">-1</data></node>")
            .replace("<node id=\"c\"/>", "<node id=\"c\"><data key=\"kx\">0</data></node>")
            .replace("<node id=\"b\"/>", "<node id=\"b\"><data key=\"kx\">3</data></node>");
        assert_eq!(read_graphml(&with_xy).unwrap().positions, Some(vec![(1.5, -1.0), (0.0, 2.0), (3.0, 2.0)]));
        // A node without x: no coordinates at all.
        let partial = with_xy.replace("<data key=\"kx\">0</data>", "");
        assert_eq!(read_graphml(&partial).unwrap().positions, None);
        assert_eq!(read_graphml(NETWORKX).unwrap().positions, None);
        let bad = read_graphml(&with_xy.replace(">1.5<", ">left<")).unwrap_err();
        assert_eq!(bad.message, "coordinate x \"left\" must be a finite number");
    }

    #[test]
    fn graphml_problems_give_the_line() {
        let e = |text: &str| read_graphml(text).unwrap_err();
        assert!(e("<graphml><graph>").message.starts_with("not valid XML"));
        assert_eq!(e("<gml/>").message, "not a GraphML file: the root element is <gml>, not <graphml>");
        assert_eq!(e("<graphml/>").message, "the file has no <graph> element");
        assert_eq!(
            e(&NETWORKX
                .replace("target=\"b\">\n      <data key=\"d0\">0.3", "target=\"q\">\n      <data key=\"d0\">0.3")),
            at(12, "the target \"q\" of this <edge> is not a <node>".into())
        );
        assert_eq!(
            e(&NETWORKX.replace("<node id=\"b\"/>", "<node id=\"a\"/>")),
            at(8, "node \"a\" is declared twice".into())
        );
        assert_eq!(
            e(&NETWORKX.replace(">0.3<", ">heavy<")),
            at(13, "weight \"heavy\" must be a finite number > 0".into())
        );
        let missing = e(&NETWORKX.replace("<data key=\"d0\">0.3</data>", ""));
        assert_eq!(missing.line, Some(12));
        assert!(missing.message.contains("has no weight"), "{}", missing.message);
        let nodes = (0..1026).map(|k| format!("<node id=\"{k}\"/>")).collect::<Vec<_>>().concat();
        assert!(e(&format!("<graphml><graph>{nodes}</graph></graphml>")).message.starts_with("more than 1025 nodes"));
        assert_eq!(
            e("<graphml><graph><node id=\"1\"/></graph></graphml>").message,
            "the file has no edges; a game needs at least one edge"
        );
    }

    #[test]
    fn formats_by_extension() {
        assert_eq!(Format::of(Path::new("a/net.GraphML")), Some(Format::GraphMl));
        assert_eq!(Format::of(Path::new("edges.csv")), Some(Format::Csv));
        assert_eq!(Format::of(Path::new("edges.txt")), None);
        assert_eq!(Format::of(Path::new("edges")), None);
    }
}
