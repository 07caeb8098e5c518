// The web app is embedded with rust-embed; rebuild when any of its files changes or a file
// is added (the derive only tracks the files that existed when it last ran).
fn main() {
    println!("cargo:rerun-if-changed=../../web/app");
    println!("cargo:rerun-if-changed=assets");
}
