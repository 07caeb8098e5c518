use crate::util::*;

#[test]
fn twemoji_chair_table_lists_nineteen_parts() {
    let o = clipflip(&[
        "parts",
        fixture("corpus/twemoji/1fa91.svg").to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let out = stdout(&o);
    assert!(out.contains("19 parts"), "{out}");
    assert!(out.lines().any(|l| l.starts_with("path0/0 ")), "{out}");
}
