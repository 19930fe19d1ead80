fn main() {
    let path = std::env::args().nth(1).unwrap();
    let text = std::fs::read_to_string(path).unwrap();
    let ts: proc_macro2::TokenStream = text.parse().unwrap();
    match humanvib_engine::compile_family(ts) {
        Ok(f) => for m in f.members { println!("ok {} {}", m.model.type_name, m.model.name) },
        Err(e) => for e in e { let s = e.span().start(); println!("error at {}:{}: {}", s.line, s.column, e) },
    }
}
