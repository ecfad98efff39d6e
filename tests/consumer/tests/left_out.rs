//! The build script's halfway has only the features `Cargo.toml` names: asking it for a
//! writer or a reader left out is an error that names the feature, not a missing item at
//! compile time nor a panic (`build.rs` wrote what it said).

#[test]
fn a_writer_and_a_reader_left_out_are_refused_by_feature_name() {
    let said = include_str!(concat!(env!("OUT_DIR"), "/left_out.txt"));
    let (msl, wgsl) = said.split_once("\n---\n").unwrap();
    assert!(
        msl.contains("blinn_phong.frag")
            && msl.contains("no MSL writer")
            && msl.contains("the `msl` feature"),
        "{msl}"
    );
    assert!(
        wgsl.contains("in.wgsl")
            && wgsl.contains("no WGSL reader")
            && wgsl.contains("the `wgsl-in` feature"),
        "{wgsl}"
    );
}
