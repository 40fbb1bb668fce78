//! Stops a build for x86-64 CPU features the building machine does not have.
//!
//! The workspace builds for x86-64-v3 (see its `.cargo/config.toml`). On a machine whose
//! CPU lacks AVX2 or FMA, the tests and the study would build and then die of an illegal
//! instruction; this says so before, with the way out. It checks only a native build
//! (host and target the same), and only the features the build asks for.
fn main() {
    println!("cargo::rerun-if-changed=build.rs");
    println!("cargo::rerun-if-env-changed=RUSTFLAGS");
    #[cfg(target_arch = "x86_64")]
    {
        let var = |name: &str| std::env::var(name).unwrap_or_default();
        if var("HOST") != var("TARGET") {
            return;
        }
        let asked = var("CARGO_CFG_TARGET_FEATURE");
        let asked: Vec<&str> = asked.split(',').collect();
        let present = [
            ("avx", std::arch::is_x86_feature_detected!("avx")),
            ("avx2", std::arch::is_x86_feature_detected!("avx2")),
            ("fma", std::arch::is_x86_feature_detected!("fma")),
            ("bmi1", std::arch::is_x86_feature_detected!("bmi1")),
            ("bmi2", std::arch::is_x86_feature_detected!("bmi2")),
            ("lzcnt", std::arch::is_x86_feature_detected!("lzcnt")),
            ("movbe", std::arch::is_x86_feature_detected!("movbe")),
            ("f16c", std::arch::is_x86_feature_detected!("f16c")),
        ];
        let missing: Vec<&str> = present
            .iter()
            .filter(|&&(name, here)| asked.contains(&name) && !here)
            .map(|&(name, _)| name)
            .collect();
        if !missing.is_empty() {
            eprintln!(
                "this build targets x86-64-v3 (.cargo/config.toml), but this machine's CPU lacks \
                 {}; build for the baseline instead: RUSTFLAGS=\"-C target-cpu=x86-64\" cargo ...",
                missing.join(", ")
            );
            std::process::exit(1);
        }
    }
}
