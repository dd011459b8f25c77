//! Where each description starts in the text.
//!
//! ron 0.12 tells where the text is wrong (`SpannedError`), but not where a value it read
//! was: a `Deserialize` impl only sees serde's generic `Deserializer`, which has no position,
//! and the one way ron lets a value see its source text (`RawValue`) would parse every level
//! of the graph again. So, once ron has accepted the text, one more pass reads its outline:
//! every value's first line and column, with the values inside it by field name and by list
//! index. [`locate`] then walks the descriptions and the outline together and places each
//! [`Located`] description. Matching by field name and index, not by the order of reading,
//! keeps it right whatever order the fields are written in; a value the outline does not
//! know (left out, so taking its default) takes the place of the value that holds it.
//!
//! Before ron reads the text, [`check_nesting`] makes one flat pass over it and refuses
//! nodes or brackets nested deeper than the limits, so that no later step meets a deeper
//! text. The outline and the walks over the descriptions are recursive, on a stack that
//! grows when it runs low ([`grow`]).

use super::*;

/// Runs `f` on a stack with room for one more level of a recursive walk, moving to a new
/// stack segment when the current one runs low: deep files cannot overflow the stack of any
/// thread, however small.
pub(crate) fn grow<R>(f: impl FnOnce() -> R) -> R {
    stacker::maybe_grow(64 * 1024, 1024 * 1024, f)
}

/// Refuses nodes nested deeper than [`MAX_NESTING`] and brackets deeper than
/// [`MAX_BRACKETS`], at the first value too deep. One pass, no recursion: a file of a
/// million levels is refused as fast as it is read.
pub(super) fn check_nesting(text: &str) -> Result<(), (Position, SceneErrorKind)> {
    let mut s = Scanner::new(text);
    // Each open bracket, and whether it is a `children` list.
    let mut open: Vec<bool> = Vec::new();
    let mut lists = 0;
    let mut children_next = false;
    loop {
        s.skip_trivia();
        let at = s.here();
        let too_deep = |what, limit| Err((at, SceneErrorKind::TooDeep { what, limit }));
        let rest = s.rest();
        match s.peek() {
            None => return Ok(()),
            Some('(' | '[' | '{') => {
                if open.len() == MAX_BRACKETS {
                    return too_deep("brackets", MAX_BRACKETS);
                }
                s.bump();
                open.push(children_next);
                lists += usize::from(children_next);
            }
            Some(')' | ']' | '}') => {
                s.bump();
                if open.pop() == Some(true) {
                    lists -= 1;
                }
            }
            Some('"') => s.string(),
            Some('\'') => s.character(),
            Some('r') if is_raw_string(&rest[1..]) => {
                s.bump();
                s.raw_string();
            }
            Some('b') if rest[1..].starts_with(['"', '\'']) || rest[1..].starts_with("r\"") => {
                s.bump();
            }
            Some(c) if is_word(c) => {
                if let Some(name) = s.field_name() {
                    children_next = name == "children";
                    continue;
                }
                // A node in a `children` list, one level below the node of the list.
                if open.last() == Some(&true) && lists + 1 > MAX_NESTING {
                    return too_deep("nodes", MAX_NESTING);
                }
                s.word();
            }
            _ => {
                s.bump();
            }
        }
        children_next = false;
    }
}

/// The outline of one value: where it starts, and the values inside it.
#[derive(Debug, Default)]
struct Outline<'t> {
    at: Position,
    /// `name: value` entries of a struct.
    fields: Vec<(&'t str, Outline<'t>)>,
    /// The elements of a list or tuple (and the keys of a map).
    items: Vec<Outline<'t>>,
}

impl Drop for Outline<'_> {
    /// Drops what is inside on a stack that grows when it runs low (a deep file has a deep
    /// outline).
    fn drop(&mut self) {
        if !(self.fields.is_empty() && self.items.is_empty()) {
            let inside = (
                std::mem::take(&mut self.fields),
                std::mem::take(&mut self.items),
            );
            grow(|| drop(inside));
        }
    }
}

impl<'t> Outline<'t> {
    /// A value with nothing inside, so far.
    fn default_at(at: Position) -> Self {
        Outline {
            at,
            fields: Vec::new(),
            items: Vec::new(),
        }
    }

    /// The value of field `name`. A newtype written with its own parentheses,
    /// `Sphere((radius: 1.0))`, has its fields one level down.
    fn field(&self, name: &str) -> Option<&Outline<'t>> {
        let own = self.fields.iter().find(|(n, _)| *n == name).map(|(_, o)| o);
        match (own, self.items.as_slice()) {
            (None, [inner]) => inner.field(name),
            _ => own,
        }
    }
}

/// Places every [`Located`] description of `scene` at its value in `text` (which ron has
/// accepted).
pub(super) fn locate(text: &str, scene: &mut Located<SceneDesc>) {
    scene.locate(&Scanner::new(text).document());
}

/// Reads the outline of a RON text. It follows ron's lexical rules (comments, strings, raw
/// strings, characters) only as far as needed to find where values start and end; it runs on
/// text that [`check_nesting`] and ron accepted, so its recursion is bounded.
#[derive(Clone, Copy)]
struct Scanner<'t> {
    text: &'t str,
    /// Byte offset of the next character.
    offset: usize,
    line: usize,
    column: usize,
}

impl<'t> Scanner<'t> {
    fn new(text: &'t str) -> Scanner<'t> {
        Scanner {
            text,
            offset: 0,
            line: 1,
            column: 1,
        }
    }

    fn rest(&self) -> &'t str {
        &self.text[self.offset..]
    }

    fn peek(&self) -> Option<char> {
        self.rest().chars().next()
    }

    fn here(&self) -> Position {
        Position {
            line: self.line,
            column: self.column,
        }
    }

    fn bump(&mut self) -> Option<char> {
        let c = self.peek()?;
        self.offset += c.len_utf8();
        if c == '\n' {
            self.line += 1;
            self.column = 1;
        } else {
            self.column += 1;
        }
        Some(c)
    }

    fn bump_while(&mut self, mut keep: impl FnMut(char) -> bool) {
        while self.peek().is_some_and(&mut keep) {
            self.bump();
        }
    }

    /// Skips white space and comments (block comments nest, as in ron).
    fn skip_trivia(&mut self) {
        loop {
            let rest = self.rest();
            if rest.starts_with(char::is_whitespace) {
                self.bump();
            } else if rest.starts_with("//") {
                self.bump_while(|c| c != '\n');
            } else if rest.starts_with("/*") {
                let mut depth = 0usize;
                loop {
                    let rest = self.rest();
                    if rest.is_empty() {
                        return;
                    } else if rest.starts_with("/*") {
                        depth += 1;
                        self.bump();
                    } else if rest.starts_with("*/") {
                        depth -= 1;
                        self.bump();
                        if depth == 0 {
                            self.bump();
                            break;
                        }
                    }
                    self.bump();
                }
            } else {
                return;
            }
        }
    }

    /// The whole text: inner attributes (`#![enable(…)]`), then one value.
    fn document(mut self) -> Outline<'t> {
        loop {
            self.skip_trivia();
            if !self.rest().starts_with("#!") {
                return self.value();
            }
            self.bump();
            self.bump();
            self.value();
        }
    }

    fn value(&mut self) -> Outline<'t> {
        grow(|| self.value_here())
    }

    fn value_here(&mut self) -> Outline<'t> {
        self.skip_trivia();
        let at = self.here();
        let rest = self.rest();
        match self.peek() {
            Some(open @ ('(' | '[' | '{')) => {
                self.bump();
                self.contents(at, matching(open))
            }
            Some('"') => {
                self.string();
                Outline::default_at(at)
            }
            Some('\'') => {
                self.character();
                Outline::default_at(at)
            }
            Some('r') if is_raw_string(&rest[1..]) => {
                self.bump();
                self.raw_string();
                Outline::default_at(at)
            }
            Some('b') if rest[1..].starts_with(['"', '\'']) || rest[1..].starts_with("r\"") => {
                self.bump();
                self.value();
                Outline::default_at(at)
            }
            Some(c) if is_word(c) => {
                let name = self.word();
                let mut after = *self;
                after.skip_trivia();
                if after.peek() != Some('(') {
                    return Outline::default_at(at);
                }
                *self = after;
                self.bump();
                let mut inner = self.contents(at, ')');
                // `Some(x)` is x (IMPLICIT_SOME lets files leave it out, and paths do).
                if name == "Some" && inner.fields.is_empty() && inner.items.len() == 1 {
                    inner.items.pop().unwrap_or_default()
                } else {
                    inner
                }
            }
            _ => {
                self.bump();
                Outline::default_at(at)
            }
        }
    }

    /// The inside of `(…)`, `[…]` or `{…}`, up to and including `close`.
    fn contents(&mut self, at: Position, close: char) -> Outline<'t> {
        let mut outline = Outline::default_at(at);
        loop {
            self.skip_trivia();
            match self.peek() {
                None => break,
                Some(c) if c == close => {
                    self.bump();
                    break;
                }
                Some(',') => {
                    self.bump();
                    continue;
                }
                Some(_) => {}
            }
            if let Some(name) = self.field_name() {
                let value = self.value();
                outline.fields.push((name, value));
                continue;
            }
            outline.items.push(self.value());
            self.skip_trivia();
            if self.peek() == Some(':') {
                // A map entry: the value of a key.
                self.bump();
                self.value();
            }
        }
        outline
    }

    /// `name:` (and moves past it), or nothing (and stays).
    fn field_name(&mut self) -> Option<&'t str> {
        let mut ahead = *self;
        if !ahead.peek().is_some_and(|c| c.is_alphabetic() || c == '_') {
            return None;
        }
        let name = ahead.word();
        ahead.skip_trivia();
        if ahead.peek() != Some(':') {
            return None;
        }
        ahead.bump();
        *self = ahead;
        Some(name.strip_prefix("r#").unwrap_or(name))
    }

    /// An identifier, number or other bare word.
    fn word(&mut self) -> &'t str {
        let start = self.offset;
        self.bump_while(is_word);
        &self.text[start..self.offset]
    }

    /// `"…"` with its escapes.
    fn string(&mut self) {
        self.bump();
        while let Some(c) = self.bump() {
            match c {
                '\\' => {
                    self.bump();
                }
                '"' => return,
                _ => {}
            }
        }
    }

    /// `'c'`, `'\n'`, `'\''`.
    fn character(&mut self) {
        self.bump();
        if self.bump() == Some('\\') {
            self.bump();
        }
        self.bump_while(|c| c != '\'');
        self.bump();
    }

    /// `#…#"…"#…#` after the `r`.
    fn raw_string(&mut self) {
        let start = self.offset;
        self.bump_while(|c| c == '#');
        let hashes = self.offset - start;
        self.bump();
        let end = format!("\"{}", "#".repeat(hashes));
        while !self.rest().is_empty() && !self.rest().starts_with(&end) {
            self.bump();
        }
        for _ in 0..end.len() {
            self.bump();
        }
    }
}

/// True when the text after an `r` starts a raw string (`#…#"`).
fn is_raw_string(after_r: &str) -> bool {
    after_r.trim_start_matches('#').starts_with('"')
}

fn matching(open: char) -> char {
    match open {
        '(' => ')',
        '[' => ']',
        _ => '}',
    }
}

/// A character of an identifier (`r#raw` ones too) or a number (`-1.5e3`, `0x1F`, `inf`).
fn is_word(c: char) -> bool {
    c.is_alphanumeric() || matches!(c, '_' | '.' | '+' | '-' | '#')
}

/// A description with [`Located`] descriptions inside.
trait Locate {
    /// Places what is inside, given the outline of this value.
    fn locate(&mut self, outline: &Outline<'_>);
}

impl<T: Locate> Locate for Located<T> {
    fn locate(&mut self, outline: &Outline<'_>) {
        self.at = outline.at;
        self.value.locate(outline);
    }
}

impl<T: Locate> Locate for Option<T> {
    fn locate(&mut self, outline: &Outline<'_>) {
        if let Some(value) = self {
            value.locate(outline);
        }
    }
}

impl<T: Locate> Locate for Vec<T> {
    fn locate(&mut self, outline: &Outline<'_>) {
        for (i, value) in self.iter_mut().enumerate() {
            value.locate(outline.items.get(i).unwrap_or(outline));
        }
    }
}

/// Places the field `name` of a value outlined by `outline` (at the value itself when the
/// file leaves the field out).
fn field<T: Locate>(value: &mut T, outline: &Outline<'_>, name: &str) {
    value.locate(outline.field(name).unwrap_or(outline));
}

/// Descriptions with nothing located inside.
macro_rules! leaves {
    ($($t:ty),*) => {$(
        impl Locate for $t {
            fn locate(&mut self, _: &Outline<'_>) {}
        }
    )*};
}
leaves!(
    (u32, u32),
    f64,
    ScreenDesc,
    Option<Vec<Step>>,
    InterpolatorDesc,
    GeometryDesc,
    TextureDesc,
    TextureAttributesDesc
);

impl Locate for ViewDesc {
    fn locate(&mut self, outline: &Outline<'_>) {
        field(&mut self.field_of_view, outline, "field_of_view");
        field(
            &mut self.front_clip_distance,
            outline,
            "front_clip_distance",
        );
        field(&mut self.back_clip_distance, outline, "back_clip_distance");
        field(&mut self.screen, outline, "screen");
        field(
            &mut self.view_platform_transform,
            outline,
            "view_platform_transform",
        );
    }
}

impl Locate for SceneDesc {
    fn locate(&mut self, outline: &Outline<'_>) {
        field(&mut self.window, outline, "window");
        field(&mut self.view, outline, "view");
        field(&mut self.shared_groups, outline, "shared_groups");
        field(&mut self.branch_graphs, outline, "branch_graphs");
    }
}

impl Locate for SharedGroupDesc {
    fn locate(&mut self, outline: &Outline<'_>) {
        field(&mut self.children, outline, "children");
    }
}

impl Locate for NodeDesc {
    fn locate(&mut self, outline: &Outline<'_>) {
        grow(|| self.locate_here(outline))
    }
}

impl NodeDesc {
    fn locate_here(&mut self, outline: &Outline<'_>) {
        match self {
            NodeDesc::BranchGroup(g) | NodeDesc::Group(g) => {
                field(&mut g.children, outline, "children")
            }
            NodeDesc::TransformGroup(t) => {
                field(&mut t.interpolators, outline, "interpolators");
                field(&mut t.children, outline, "children");
            }
            NodeDesc::Switch(s) => field(&mut s.children, outline, "children"),
            NodeDesc::Shape3D(s) => {
                field(&mut s.geometry, outline, "geometry");
                field(&mut s.appearance, outline, "appearance");
            }
            NodeDesc::Sphere(SphereDesc { appearance, .. })
            | NodeDesc::Box(BoxDesc { appearance, .. })
            | NodeDesc::Cylinder(RoundDesc { appearance, .. })
            | NodeDesc::Cone(RoundDesc { appearance, .. }) => {
                field(appearance, outline, "appearance")
            }
            NodeDesc::ColorCube(_)
            | NodeDesc::AmbientLight(_)
            | NodeDesc::DirectionalLight(_)
            | NodeDesc::PointLight(_)
            | NodeDesc::SpotLight(_)
            | NodeDesc::Background(_)
            | NodeDesc::LinearFog(_)
            | NodeDesc::ExponentialFog(_)
            | NodeDesc::Link(_)
            | NodeDesc::ObjectFile(_) => {}
        }
    }
}

impl Locate for AppearanceDesc {
    fn locate(&mut self, outline: &Outline<'_>) {
        field(&mut self.texture, outline, "texture");
        field(&mut self.texture_attributes, outline, "texture_attributes");
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(line: usize, column: usize) -> Position {
        Position { line, column }
    }

    #[test]
    fn the_outline_places_values_by_field_and_index() {
        let text = "#![enable(implicit_some)]\n// a comment (with a parenthesis\nScene(\n  title: \"a ( [ \\\" string\",\n  /* nested /* block */ ) */ branch_graphs: [\n    BranchGroup(children: [ Sphere(radius: 1.0), Box(appearance: Some((texture: (file: r#\"x\")\"#)))) ]),\n  ],\n)\n";
        let o = Scanner::new(text).document();
        assert_eq!(o.at, at(3, 1));
        assert_eq!(o.field("title").unwrap().at, at(4, 10));
        let graphs = o.field("branch_graphs").unwrap();
        assert_eq!(graphs.at, at(5, 45));
        let children = graphs.items[0].field("children").unwrap();
        assert_eq!(graphs.items[0].at, at(6, 5));
        assert_eq!(children.items[0].at, at(6, 29));
        assert_eq!(children.items[1].at, at(6, 50));
        let appearance = children.items[1].field("appearance").unwrap();
        assert_eq!(appearance.at, at(6, 71), "Some(…) is its content");
        assert_eq!(appearance.field("texture").unwrap().at, at(6, 81));
        assert!(o.field("view").is_none());
    }

    #[test]
    fn a_newtype_in_its_own_parentheses_has_its_fields_inside() {
        let o = Scanner::new("Sphere((appearance: ()))").document();
        assert_eq!(o.field("appearance").unwrap().at, at(1, 21));
    }

    #[test]
    fn any_text_gives_an_outline_without_panicking() {
        for text in [
            "",
            "(",
            ")",
            "r#",
            "b'",
            "'",
            "\"",
            "/*",
            "a: b: c",
            "Some(",
            "[1, 2",
            "r##\"x\"#",
            "é(ü: 'ß')",
            "{1: (a: 2)}",
            "b",
            "r",
            "children: [[[",
            "]]]",
        ] {
            Scanner::new(text).document();
            assert!(check_nesting(text).is_ok(), "{text}");
        }
    }
}
