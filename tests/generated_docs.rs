//! Every public item of a generated module — `DOF`, `JOINT_NAMES`, the
//! limits, the functions, `AllTerms` and its fields, `pub mod f32` — has a
//! doc comment, so that `cargo doc` on the crate that includes the module
//! shows what each is (units, order, what "infinite" means).

use kanegen::codegen::Config;
use std::path::Path;

/// The doc text of an item's attributes (`///` lines are `#[doc = "…"]`).
fn doc(attrs: &[syn::Attribute]) -> String {
    attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                syn::Expr::Lit(syn::ExprLit { lit: syn::Lit::Str(s), .. }) => Some(s.value()),
                _ => None,
            },
            _ => None,
        })
        .collect::<Vec<_>>()
        .join("\n")
}

fn is_pub(v: &syn::Visibility) -> bool {
    matches!(v, syn::Visibility::Public(_))
}

/// `(path, doc)` of every public item, recursively.
fn public_items(items: &[syn::Item], prefix: &str, out: &mut Vec<(String, String)>) {
    for item in items {
        match item {
            syn::Item::Const(c) if is_pub(&c.vis) => out.push((format!("{prefix}{}", c.ident), doc(&c.attrs))),
            syn::Item::Fn(f) if is_pub(&f.vis) => out.push((format!("{prefix}{}", f.sig.ident), doc(&f.attrs))),
            syn::Item::Struct(s) if is_pub(&s.vis) => {
                out.push((format!("{prefix}{}", s.ident), doc(&s.attrs)));
                for f in &s.fields {
                    if is_pub(&f.vis) {
                        let name = f.ident.as_ref().map(|i| i.to_string()).unwrap_or_default();
                        out.push((format!("{prefix}{}.{name}", s.ident), doc(&f.attrs)));
                    }
                }
            }
            syn::Item::Mod(m) if is_pub(&m.vis) => {
                out.push((format!("{prefix}{}", m.ident), doc(&m.attrs)));
                if let Some((_, inner)) = &m.content {
                    public_items(inner, &format!("{prefix}{}::", m.ident), out);
                }
            }
            _ => {}
        }
    }
}

#[test]
fn every_public_item_of_a_generated_module_is_documented() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    for robot in ["robots/ur10.toml", "robots/panda.toml"] {
        let code = Config::from_file(root.join(robot)).generate().unwrap().code;
        let file = syn::parse_file(&code).unwrap();
        let mut items = Vec::new();
        public_items(&file.items, "", &mut items);
        let undocumented: Vec<&str> =
            items.iter().filter(|(_, d)| d.trim().is_empty()).map(|(n, _)| n.as_str()).collect();
        assert!(undocumented.is_empty(), "{robot}: undocumented: {undocumented:?}");
        let doc_of = |name: &str| items.iter().find(|(n, _)| n == name).map(|(_, d)| d.clone()).unwrap();
        assert!(doc_of("DOF").contains("Number of moving joints"), "{robot}");
        assert!(doc_of("JOINT_NAMES").contains("order of every joint vector"), "{robot}");
        assert!(doc_of("POSITION_LIMITS").contains("rad; m for prismatic joints"), "{robot}");
        assert!(doc_of("VELOCITY_LIMITS").contains("infinite where none is given"), "{robot}");
        assert!(doc_of("TORQUE_LIMITS").contains("N·m"), "{robot}");
        assert!(items.iter().any(|(n, _)| n == "f32::torques"), "{robot}: the f32 module is walked");
    }
}
