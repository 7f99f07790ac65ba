//! The front end: source text to tokens, preprocessing, and parsing into the AST.

pub mod ast;
pub mod lexer;
pub mod parser;
pub mod preprocess;
pub mod token;
