//! `--approximation sonine-n --order K` on the command line: JSON keys, the three commands, and bad input
//! (named `--order`, exit 2, no panic).

use std::process::Command;

fn enskog(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_enskog")).args(args).output().expect("binary runs")
}

#[test]
fn steady_json_carries_the_sonine_coefficients() {
    let out = enskog(&["steady", "--approximation", "sonine-n", "--order", "5", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["order"], 5);
    assert_eq!(v["approximation"], "sonine-n");
    let a = v["sonine_coefficients"].as_array().unwrap();
    assert_eq!(a.len(), 2);
    for (i, species) in a.iter().enumerate() {
        let species = species.as_array().unwrap();
        assert_eq!(species.len(), 4, "a_2..a_5");
        // lambda_i = 2 a_2^(i), a3_i = a_3^(i)
        let lambda = v[if i == 0 { "lambda1" } else { "lambda2" }].as_f64().unwrap();
        assert_eq!(2.0 * species[0].as_f64().unwrap(), lambda);
        assert_eq!(species[1].as_f64().unwrap(), v["a3"][i].as_f64().unwrap());
    }
    // the default order is 6; without sonine-n there is no such key
    let out = enskog(&["steady", "--approximation", "sonine-n", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["order"], 6);
    let out = enskog(&["steady", "--approximation", "sonine2", "--json"]);
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(v.get("sonine_coefficients").is_none() && v.get("order").is_none());
}

#[test]
fn sweep_and_transient_take_the_order() {
    let out = enskog(&[
        "sweep",
        "--parameter",
        "alpha",
        "--from",
        "0.8",
        "--to",
        "0.9",
        "--points",
        "2",
        "--approximation",
        "sonine-n",
        "--order",
        "3",
        "--json",
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    for p in v.as_array().unwrap() {
        assert_eq!(p["sonine_coefficients"][1].as_array().unwrap().len(), 2);
    }
    let out = enskog(&["transient", "--approximation", "sonine-n", "--order", "3", "--samples", "3", "--json"]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let v: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let last = v.as_array().unwrap().last().unwrap().clone();
    assert!(last["a3"][1].as_f64().unwrap() < 0.0, "{last}");
}

/// K < 2, a non-integer, above the maximum, and an order with another approximation: exit 2 naming --order.
#[test]
fn bad_orders_are_named() {
    for (command, order, approximation) in [
        ("steady", "1", "sonine-n"),
        ("steady", "2.5", "sonine-n"),
        ("steady", "9", "sonine-n"),
        ("steady", "-3", "sonine-n"),
        ("steady", "four", "sonine-n"),
        ("steady", "3", "sonine2"),
        ("sweep", "1", "sonine-n"),
        ("sweep", "3.0", "sonine-n"),
        ("transient", "0", "sonine-n"),
        ("transient", "12", "sonine-n"),
    ] {
        let mut args = vec![command, "--approximation", approximation, "--order", order];
        if command == "sweep" {
            args.extend(["--parameter", "alpha", "--from", "0.8", "--to", "0.9", "--points", "2"]);
        }
        let out = enskog(&args);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{command} --order {order}: {err}");
        assert!(err.contains("--order"), "{command} --order {order}: {err}");
        assert!(!err.contains("panicked"), "{err}");
    }
}
