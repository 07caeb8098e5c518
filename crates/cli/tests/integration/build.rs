//! `clipflip build`: every output, the benchmark scores with the exact guide, steps, the
//! saved guide, and bad input.

use crate::util::*;

fn case(name: &str, file: &str) -> String {
    fixture(&format!("benchmark/{name}/{file}"))
        .to_str()
        .unwrap()
        .to_string()
}

/// Every `o` of an OBJ is closed: each edge used once in each direction.
fn assert_obj_closed(obj: &str) -> usize {
    let mut objects: Vec<(String, Vec<[usize; 3]>)> = Vec::new();
    for line in obj.lines() {
        let mut it = line.split_whitespace();
        match it.next() {
            Some("o") => objects.push((it.collect::<Vec<_>>().join(" "), Vec::new())),
            Some("f") => {
                let v: Vec<usize> = it.map(|t| t.parse().unwrap()).collect();
                assert_eq!(v.len(), 3);
                objects.last_mut().unwrap().1.push([v[0], v[1], v[2]]);
            }
            _ => {}
        }
    }
    for (name, tris) in &objects {
        let mut edges = std::collections::HashMap::new();
        for t in tris {
            for k in 0..3 {
                *edges.entry((t[k], t[(k + 1) % 3])).or_insert(0) += 1;
            }
        }
        for (&(a, b), &n) in &edges {
            assert!(
                n == 1 && edges.get(&(b, a)) == Some(&1),
                "object {name}: edge {a}-{b} is not shared by exactly two faces"
            );
        }
    }
    objects.len()
}

#[test]
fn build_with_the_exact_guide_writes_everything_and_scores_on_the_benchmark() {
    let index: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(fixture("benchmark/index.json")).unwrap())
            .unwrap();
    for entry in index.as_array().unwrap() {
        let name = entry["name"].as_str().unwrap();
        let view = entry["view"].as_str().unwrap();
        let out = temp_dir(&format!("build-{name}"));
        let o = clipflip(&[
            "build",
            &case(name, "clipart.svg"),
            "-a",
            &case(name, "annotations.json"),
            "--guide",
            &case(name, "guide_exact.obj"),
            "--guide-frame",
            "world",
            // The benchmark's truths are boxes and prisms, built flat.
            "--profiles",
            "flat",
            "-o",
            out.to_str().unwrap(),
        ]);
        assert!(o.status.success(), "{name}: {}", stderr(&o));
        let mut expected = vec![
            "model.glb".to_string(),
            "model.obj".into(),
            "model.mtl".into(),
            "model.ply".into(),
            "layout.json".into(),
        ];
        for v in ["front", "right", "top", "upper45"].iter().chain([&view]) {
            expected.push(format!("scaffold-{v}.svg"));
            expected.push(format!("scaffold-{v}.png"));
        }
        for f in &expected {
            assert!(out.join(f).is_file(), "{name}: {f} missing");
        }
        let obj = std::fs::read_to_string(out.join("model.obj")).unwrap();
        let n = assert_obj_closed(&obj);
        assert_eq!(n as u64, entry["instances"].as_u64().unwrap(), "{name}");
        let layout = read_layout(&out);
        assert_eq!(layout["instances"].as_array().unwrap().len(), n);
        assert!(layout["cost"]["total"].is_number());

        // Scores of DESIGN.md / the benchmark README against the truth.
        let truth =
            clipflip_eval::Assembly::from_obj(&std::fs::read(case(name, "truth.obj")).unwrap())
                .unwrap();
        let recon = clipflip_eval::Assembly::from_obj(obj.as_bytes()).unwrap();
        let scores = clipflip_eval::score(
            &truth,
            &recon,
            view.parse().unwrap(),
            &clipflip_eval::ScoreOptions::default(),
        )
        .unwrap();
        println!(
            "{name}: novel-view IoU {:.4}, volume IoU {:.4}",
            scores.novel_mean, scores.volume
        );
        assert!(
            scores.volume >= 0.97,
            "{name}: volume IoU {}",
            scores.volume
        );
        assert!(
            scores.novel_mean >= 0.98,
            "{name}: novel IoU {}",
            scores.novel_mean
        );
        let _ = std::fs::remove_dir_all(&out);
    }
}

#[test]
fn build_with_the_builtin_guide_steps_views_and_saved_guide() {
    let out = temp_dir("build-builtin");
    let guide = out.join("guide.ply");
    let svg = fixture("corpus/twemoji/1fa91.svg");
    let o = clipflip(&[
        "build",
        svg.to_str().unwrap(),
        "--views",
        "right,az30,el20",
        "--size",
        "128",
        "--steps",
        "--save-guide",
        guide.to_str().unwrap(),
        "--report",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(o.status.success(), "{}", stderr(&o));
    let report = stdout(&o);
    assert!(report.contains("path0/0"), "{report}");
    for f in [
        "scaffold-front.svg",
        "scaffold-front.png",
        "scaffold-right.svg",
        "scaffold-az30el20.png",
        "scaffold-right-step1.svg",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
    assert!(!out.join("scaffold-top.svg").exists());
    let png = std::fs::read(out.join("scaffold-right.png")).unwrap();
    // PNG IHDR: width and height at bytes 16..24; the longer side is --size.
    let w = u32::from_be_bytes(png[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(png[20..24].try_into().unwrap());
    assert_eq!(w.max(h), 128);
    let step = std::fs::read_to_string(out.join("scaffold-right-step1.svg")).unwrap();
    assert!(step.contains("clipflip-highlight"));
    let saved = std::fs::read(&guide).unwrap();
    assert!(saved.starts_with(b"ply\n"));
    let _ = std::fs::remove_dir_all(&out);
}

#[test]
fn build_rejects_bad_input_with_a_named_culprit() {
    let out = temp_dir("build-bad");
    let o_str = out.to_str().unwrap();
    let svg = case("park_bench_front", "clipart.svg");
    let missing = out.join("nope.svg");
    assert_bad_input(
        &clipflip(&["build", missing.to_str().unwrap(), "-o", o_str]),
        "nope.svg",
    );
    let bad_ann = out.join("bad.json");
    std::fs::write(
        &bad_ann,
        r#"{"version": 1, "parts": {"ghost": {"copies": 2}}}"#,
    )
    .unwrap();
    let o = clipflip(&["build", &svg, "-a", bad_ann.to_str().unwrap(), "-o", o_str]);
    assert_bad_input(&o, "bad.json");
    assert!(stderr(&o).contains("ghost"), "{}", stderr(&o));
    assert_bad_input(
        &clipflip(&["build", &svg, "--views", "diagonal", "-o", o_str]),
        "diagonal",
    );
    let bad_guide = out.join("guide.obj");
    std::fs::write(&bad_guide, "v 1 2\nf 1 2 9\n").unwrap();
    assert_bad_input(
        &clipflip(&[
            "build",
            &svg,
            "--guide",
            bad_guide.to_str().unwrap(),
            "-o",
            o_str,
        ]),
        "guide.obj",
    );
    let not_svg = out.join("x.svg");
    std::fs::write(&not_svg, "hello").unwrap();
    assert_bad_input(
        &clipflip(&["build", not_svg.to_str().unwrap(), "-o", o_str]),
        "x.svg",
    );
    // The output folder is the input's folder and an output would overwrite an input.
    let dir = temp_dir("build-overwrite");
    let input = dir.join("model.obj");
    std::fs::copy(case("park_bench_front", "truth.obj"), &input).unwrap();
    let before = std::fs::read(&input).unwrap();
    let o = clipflip(&[
        "build",
        &svg,
        "--guide",
        input.to_str().unwrap(),
        "--guide-frame",
        "world",
        "-o",
        dir.to_str().unwrap(),
    ]);
    assert_bad_input(&o, "model.obj");
    assert_eq!(
        std::fs::read(&input).unwrap(),
        before,
        "the input is untouched"
    );
    assert!(
        std::fs::read_dir(&dir).unwrap().all(|e| {
            let n = e.unwrap().file_name();
            !n.to_string_lossy().contains(".tmp")
        }),
        "no temp file left"
    );
    let _ = std::fs::remove_dir_all(&out);
    let _ = std::fs::remove_dir_all(&dir);
}

/// `--raster zbuffer` renders the PNGs by the independent z-buffer: not the same bytes as
/// the default fill of the exact visible regions, yet the same picture on nearly every
/// covered pixel, and the SVGs do not change.
#[test]
fn raster_zbuffer_draws_the_same_scaffold_by_another_method() {
    let svg = fixture("corpus/twemoji/1fa91.svg");
    let mut png = Vec::new();
    let mut svgs = Vec::new();
    for raster in ["vector", "zbuffer"] {
        let out = temp_dir(&format!("build-raster-{raster}"));
        let o = clipflip(&[
            "build",
            svg.to_str().unwrap(),
            "--views",
            "upper45",
            "--raster",
            raster,
            "-o",
            out.to_str().unwrap(),
        ]);
        assert_eq!(o.status.code(), Some(0), "{}", stderr(&o));
        png.push(read_rgba(&out.join("scaffold-upper45.png")).2);
        svgs.push(std::fs::read_to_string(out.join("scaffold-upper45.svg")).unwrap());
    }
    assert_eq!(svgs[0], svgs[1]);
    assert_eq!(png[0].len(), png[1].len());
    assert_ne!(png[0], png[1], "--raster zbuffer changed nothing");
    let (mut covered, mut agree) = (0usize, 0usize);
    for (a, b) in png[0].chunks(4).zip(png[1].chunks(4)) {
        if a[3] == 0 && b[3] == 0 {
            continue;
        }
        covered += 1;
        if a.iter().zip(b).all(|(x, y)| x.abs_diff(*y) <= 32) {
            agree += 1;
        }
    }
    let share = agree as f64 / covered as f64;
    assert!(covered > 10_000 && share >= 0.99, "{agree} of {covered}");
    let o = clipflip(&[
        "build",
        svg.to_str().unwrap(),
        "--raster",
        "scanline",
        "-o",
        "x",
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("'--raster"), "{}", stderr(&o));
}

/// Profiles: the annotation's `profile` wins over the suggestion and is recorded with its
/// source; suggested round and bevelled parts stay closed meshes inside their slabs with
/// the same layout; `--profiles flat` builds straight extrusions; a bad profile names its
/// key.
#[test]
fn profiles_come_from_annotations_or_suggestions_and_flat_turns_them_off() {
    let svg = fixture("corpus/twemoji/1fa91.svg");
    let svg = svg.to_str().unwrap();
    let dir = temp_dir("profiles");
    let ann = dir.join("a.json");
    std::fs::write(
        &ann,
        r#"{"version": 1, "parts": {"path1": {"profile": {"bevel": 0.4}}, "path0/0": {"profile": "flat"}}}"#,
    )
    .unwrap();
    let build = |extra: &[&str], out: &str| {
        let out = dir.join(out);
        let mut args = vec!["build", svg, "--size", "96", "-o", out.to_str().unwrap()];
        args.extend_from_slice(extra);
        let o = clipflip(&args);
        assert!(o.status.success(), "{}", stderr(&o));
        out
    };
    let a = ann.to_str().unwrap();
    let shaped = build(&["-a", a, "--profiles", "suggested"], "shaped");
    let default = build(&["-a", a], "default");
    let annotated = build(&["-a", a, "--profiles", "annotated"], "annotated");
    let flat = build(&["-a", a, "--profiles", "flat"], "flat");
    let (ls, lf) = (read_layout(&shaped), read_layout(&flat));
    assert_eq!(
        ls["instances"], lf["instances"],
        "profiles never move a slab"
    );
    let profiles = ls["profiles"].as_array().expect("profiles listed");
    let of = |id: &str| profiles.iter().find(|p| p["part"] == id);
    let p2 = of("path1").expect("path1 listed");
    assert_eq!(p2["source"], "annotation");
    assert_eq!(p2["profile"]["bevel"], 0.4);
    if let Some(p) = of("path0/0") {
        // Listed for its suggestion only: the annotation's flat wins.
        assert_eq!(
            (&p["profile"], &p["source"]),
            (&"flat".into(), &"annotation".into())
        );
    }
    assert!(
        profiles
            .iter()
            .any(|p| p["source"] == "suggested" && p["profile"] == "round"),
        "the chair's legs are suggested round: {profiles:?}"
    );
    // The suggestions are the default.
    assert_eq!(read_layout(&default)["profiles"], ls["profiles"]);
    // `flat` builds every part flat; `annotated` only the annotated ones, and both list
    // the suggestions.
    for p in lf["profiles"].as_array().unwrap() {
        assert_eq!(p["profile"], "flat", "{p}");
    }
    let la = read_layout(&annotated);
    for p in la["profiles"].as_array().unwrap() {
        let annotated = p["part"] == "path1" || p["part"] == "path0/0";
        let want = if annotated { "annotation" } else { "flat" };
        assert_eq!(p["source"], want, "{p}");
    }
    assert!(la["profiles"]
        .as_array()
        .unwrap()
        .iter()
        .any(|p| p["suggestion"] == "round"));
    let obj_s = std::fs::read_to_string(shaped.join("model.obj")).unwrap();
    let obj_f = std::fs::read_to_string(flat.join("model.obj")).unwrap();
    assert_eq!(assert_obj_closed(&obj_s), assert_obj_closed(&obj_f));
    // Curved parts have vertices between their slab's faces: more depths than the two
    // faces of every flat part.
    let depths = |obj: &str| {
        let mut z: Vec<u64> = obj
            .lines()
            .filter(|l| l.starts_with("v "))
            .filter_map(|l| l[2..].split_whitespace().nth(2)?.parse::<f64>().ok())
            .map(f64::to_bits)
            .collect();
        z.sort_unstable();
        z.dedup();
        z.len()
    };
    assert!(
        depths(&obj_s) > depths(&obj_f),
        "curved parts have depths inside their slabs"
    );
    // The profiled model fits inside the flat one's box: the slabs bound it.
    let bounds = |obj: &str| {
        let mut b = [f64::INFINITY, f64::NEG_INFINITY].repeat(3);
        for l in obj.lines().filter(|l| l.starts_with("v ")) {
            for (k, v) in l[2..].split_whitespace().enumerate() {
                let v: f64 = v.parse().unwrap();
                b[2 * k] = b[2 * k].min(v);
                b[2 * k + 1] = b[2 * k + 1].max(v);
            }
        }
        b
    };
    let (bs, bf) = (bounds(&obj_s), bounds(&obj_f));
    for k in 0..3 {
        assert!(bs[2 * k] >= bf[2 * k] - 1e-6 && bs[2 * k + 1] <= bf[2 * k + 1] + 1e-6);
    }

    std::fs::write(
        &ann,
        r#"{"version": 1, "parts": {"path1": {"profile": "puffy"}}}"#,
    )
    .unwrap();
    let o = clipflip(&[
        "build",
        svg,
        "-a",
        a,
        "-o",
        dir.join("bad").to_str().unwrap(),
    ]);
    assert_bad_input(&o, "parts.path1.profile");
    let o = clipflip(&[
        "build",
        svg,
        "--profiles",
        "round",
        "-o",
        dir.join("bad").to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2), "{}", stderr(&o));
    let _ = std::fs::remove_dir_all(&dir);
}
