//! Functions and statements. naga's `switch` becomes an `if` chain (ES 1.00 has none), its
//! `loop` Appendix A's `for` (`loops`), its entry point's `return` the writes to the
//! outputs. Locals are declared where the function opens, zero where the module gives no
//! initialiser (naga's locals start at zero; ES 1.00's are undefined).

use std::collections::{HashMap, HashSet};
use std::fmt::Write as _;

use naga::{Block, Expression, Handle, Statement, TypeInner};

use super::expressions::{temp, Body};
use super::loops::{self, NotFor};
use super::names::{self, Owner};
use super::refusals::{Refusal, Why};
use super::Context;
use crate::walk;

/// Which function is written.
#[derive(Clone, Copy, Debug)]
pub(super) enum Kind {
    Function(Handle<naga::Function>),
    Entry,
}

struct Writer<'a, 'c> {
    body: Body<'a, 'c>,
    out: String,
    indent: usize,
}

/// The text of one function.
pub(super) fn function(
    ctx: &Context<'_>,
    kind: Kind,
    f: &naga::Function,
) -> Result<String, Refusal> {
    let module = ctx.module;
    let stage = module.entry_points[ctx.entry_index].stage;
    let (owner, info) = match kind {
        Kind::Function(h) => (Owner::Function(h), &ctx.info[h]),
        Kind::Entry => (
            Owner::Entry(ctx.entry_index),
            ctx.info.get_entry_point(ctx.entry_index),
        ),
    };
    let mut w = Writer {
        body: Body {
            ctx,
            f,
            info,
            owner,
            stage,
            baked: HashSet::new(),
            loop_indices: HashMap::new(),
            statement_span: module
                .functions
                .iter()
                .find(|(_, g)| std::ptr::eq(*g, f))
                .map_or(naga::Span::UNDEFINED, |(h, _)| module.functions.get_span(h)),
        },
        out: String::new(),
        indent: 1,
    };
    walk::each_statement(&f.body, &mut |s| {
        if let Statement::Loop {
            body,
            continuing,
            break_if,
        } = s
        {
            if let Ok(shape) = loops::recognise(f, body, continuing, *break_if) {
                let name = ctx.names.local(owner, shape.index);
                w.body.loop_indices.insert(shape.index, name);
            }
        }
    });
    let header = w.header(kind)?;
    let _ = writeln!(w.out, "{header} {{");
    w.locals()?;
    w.block_statements(&f.body, 0)?;
    w.out.push_str("}\n\n");
    Ok(w.out)
}

impl Writer<'_, '_> {
    fn line(&mut self, text: &str) {
        for _ in 0..self.indent {
            self.out.push_str("    ");
        }
        self.out.push_str(text);
        self.out.push('\n');
    }

    fn header(&self, kind: Kind) -> Result<String, Refusal> {
        let ctx = self.body.ctx;
        let module = ctx.module;
        let Kind::Function(handle) = kind else {
            return Ok("void main()".into());
        };
        let f = self.body.f;
        let span = module.functions.get_span(handle);
        let name = ctx.names.function(handle);
        let result = match &f.result {
            Some(r) => names::declaration(module, &ctx.names, &module.types[r.ty].inner, &name)
                .map_err(|w| Refusal::at(span, w))?,
            None => format!("void {name}"),
        };
        let mut params = Vec::new();
        for (i, arg) in f.arguments.iter().enumerate() {
            let arg_name = ctx.names.argument(self.body.owner, i as u32);
            let (qualifier, inner) = match module.types[arg.ty].inner {
                TypeInner::Pointer { base, .. } => ("inout ", &module.types[base].inner),
                ref inner => ("", inner),
            };
            let decl = names::declaration(module, &ctx.names, inner, &arg_name)
                .map_err(|w| Refusal::at(span, w))?;
            params.push(format!("{qualifier}{decl}"));
        }
        Ok(format!("{result}({})", params.join(", ")))
    }

    fn locals(&mut self) -> Result<(), Refusal> {
        let ctx = self.body.ctx;
        let module = ctx.module;
        let f = self.body.f;
        for (handle, local) in f.local_variables.iter() {
            if self.body.loop_indices.contains_key(&handle) {
                continue;
            }
            let name = ctx.names.local(self.body.owner, handle);
            let inner = &module.types[local.ty].inner;
            let span = self.body.statement_span;
            let decl = names::declaration(module, &ctx.names, inner, &name)
                .map_err(|w| Refusal::at(span, w))?;
            let init = match local.init {
                Some(init) => Some(self.body.expr(init)?),
                None => names::zero_value(ctx, local.ty),
            };
            match init {
                Some(value) => self.line(&format!("{decl} = {value};")),
                None => self.line(&format!("{decl};")),
            }
        }
        Ok(())
    }

    fn block(&mut self, block: &Block) -> Result<(), Refusal> {
        self.indent += 1;
        self.block_statements(block, 0)?;
        self.indent -= 1;
        Ok(())
    }

    fn block_statements(&mut self, block: &Block, skip: usize) -> Result<(), Refusal> {
        for (statement, &span) in block.span_iter().skip(skip) {
            self.body.statement_span = span;
            self.statement(statement, span)?;
        }
        Ok(())
    }

    fn emit(&mut self, range: &naga::Range<Expression>) -> Result<(), Refusal> {
        for h in range.clone() {
            let inner = self.body.inner(h);
            if matches!(
                inner,
                TypeInner::Pointer { .. } | TypeInner::ValuePointer { .. }
            ) || self.body.is_index_expression(h)
            {
                continue;
            }
            if matches!(inner, TypeInner::Array { .. }) {
                return Err(Refusal::at(
                    self.body.span(h),
                    Why::new(
                        "ES 1.00 has no array copies (an array read whole)",
                        "read the array's elements one by one, or write GLSL ES 3.00",
                    ),
                ));
            }
            let ctx = self.body.ctx;
            let decl = names::declaration(ctx.module, &ctx.names, inner, &temp(h))
                .map_err(|w| Refusal::at(self.body.span(h), w))?;
            let value = self.body.expr(h)?;
            self.line(&format!("{decl} = {value};"));
            self.body.baked.insert(h);
        }
        Ok(())
    }

    fn statement(&mut self, statement: &Statement, span: naga::Span) -> Result<(), Refusal> {
        match *statement {
            Statement::Emit(ref range) => self.emit(range)?,
            Statement::Block(ref block) => {
                self.line("{");
                self.block(block)?;
                self.line("}");
            }
            Statement::If { condition, ref accept, ref reject } => {
                let c = self.body.expr(condition)?;
                self.line(&format!("if ({c}) {{"));
                self.block(accept)?;
                if !reject.is_empty() {
                    self.line("} else {");
                    self.block(reject)?;
                }
                self.line("}");
            }
            Statement::Switch { selector, ref cases } => self.switch(selector, cases, span)?,
            Statement::Loop { ref body, ref continuing, break_if } => self.for_loop(body, continuing, break_if, span)?,
            Statement::Break => self.line("break;"),
            Statement::Continue => self.line("continue;"),
            Statement::Return { value } => self.ret(value)?,
            Statement::Kill if self.body.stage == naga::ShaderStage::Fragment => self.line("discard;"),
            Statement::Store { pointer, value } => {
                if matches!(self.body.inner(value), TypeInner::Array { .. }) {
                    return Err(Refusal::at(span, Why::new(
                        "ES 1.00 has no array assignment",
                        "assign the elements one by one, or write GLSL ES 3.00",
                    )));
                }
                let (p, v) = (self.body.expr(pointer)?, self.body.expr(value)?);
                self.line(&format!("{p} = {v};"));
            }
            Statement::Call { function, ref arguments, result } => {
                let ctx = self.body.ctx;
                let args: Result<Vec<String>, Refusal> = arguments.iter().map(|&a| self.body.expr(a)).collect();
                let call = format!("{}({})", ctx.names.function(function), args?.join(", "));
                match result {
                    Some(r) => {
                        let decl = names::declaration(ctx.module, &ctx.names, self.body.inner(r), &temp(r))
                            .map_err(|w| Refusal::at(span, w))?;
                        self.line(&format!("{decl} = {call};"));
                        self.body.baked.insert(r);
                    }
                    None => self.line(&format!("{call};")),
                }
            }
            _ => {
                return Err(Refusal::at(span, Why::new(
                    "a statement ES 1.00 does not have (image stores, atomics, barriers, subgroup or ray operations)",
                    "write GLSL ES 3.10 or SPIR-V",
                )))
            }
        }
        Ok(())
    }

    /// The entry point's `return` writes its outputs; the vertex position goes back to GL's
    /// clip space (z in [-w, w]).
    fn ret(&mut self, value: Option<Handle<Expression>>) -> Result<(), Refusal> {
        let Some(value) = value else {
            self.line("return;");
            return Ok(());
        };
        let v = self.body.expr(value)?;
        let Owner::Entry(_) = self.body.owner else {
            self.line(&format!("return {v};"));
            return Ok(());
        };
        let ctx = self.body.ctx;
        let result_ty = ctx.module.entry_points[ctx.entry_index]
            .function
            .result
            .as_ref()
            .map(|r| r.ty);
        for output in &ctx.io.outputs {
            let source = match (output.member, result_ty) {
                (Some(m), Some(ty)) => format!("{v}.{}", ctx.names.member(ty, m)),
                _ => v.clone(),
            };
            self.line(&format!("{} = {source};", output.target));
            if output.position {
                self.line("gl_Position.z = 2.0 * gl_Position.z - gl_Position.w;");
            }
        }
        self.line("return;");
        Ok(())
    }

    fn for_loop(
        &mut self,
        body: &Block,
        continuing: &Block,
        break_if: Option<Handle<Expression>>,
        span: naga::Span,
    ) -> Result<(), Refusal> {
        let f = self.body.f;
        let shape = match loops::recognise(f, body, continuing, break_if) {
            Ok(shape) => shape,
            Err(why) => {
                let message = match why {
                    NotFor::DataDependent => "a loop whose bound or step depends on data: Appendix A of ES 1.00 (which WebGL1 enforces) allows `for` loops with constant bounds only",
                    NotFor::Shape => "a loop that is not Appendix A's `for` (one index, initialised to a constant, compared with a constant, stepped by a constant and written nowhere else): ES 1.00 and WebGL1 allow no other",
                };
                return Err(Refusal::at(span, Why::new(
                    message,
                    "write the loop as `for (int i = 0; i < N; i++)` with a constant N and `break` out early, or write GLSL ES 3.00",
                )));
            }
        };
        let ctx = self.body.ctx;
        let index = ctx.names.local(self.body.owner, shape.index);
        let inner = &ctx.module.types[f.local_variables[shape.index].ty].inner;
        let decl = names::declaration(ctx.module, &ctx.names, inner, &index)
            .map_err(|w| Refusal::at(span, w))?;
        let init = match shape.init {
            Some(init) => self.body.expr(init)?,
            None => names::zero_value(ctx, f.local_variables[shape.index].ty)
                .unwrap_or_else(|| "0".into()),
        };
        let bound = self.body.expr(shape.bound)?;
        let step = self.body.expr(shape.step)?;
        let step = if step == "1" && shape.step_op == "+=" {
            format!("{index}++")
        } else if step == "1" {
            format!("{index}--")
        } else {
            format!("{index} {} {step}", shape.step_op)
        };
        self.line(&format!(
            "for ({decl} = {init}; {index} {} {bound}; {step}) {{",
            shape.op
        ));
        self.indent += 1;
        self.block_statements(body, shape.skip)?;
        self.indent -= 1;
        self.line("}");
        Ok(())
    }

    /// A `switch` as an `if` chain: cases that fall through empty into the next share its
    /// body; `default` is the last `else`. A `break` that leaves the switch from anywhere but
    /// a case's end has no `if` equivalent and is refused.
    fn switch(
        &mut self,
        selector: Handle<Expression>,
        cases: &[naga::SwitchCase],
        span: naga::Span,
    ) -> Result<(), Refusal> {
        let sel = self.body.expr(selector)?;
        let refuse = |message: &str| {
            Refusal::at(span, Why::new(
            format!("{message}: ES 1.00 has no `switch`, and halfway writes it as an `if` chain"),
            "write the switch as `if`/`else if`, or write GLSL ES 3.00",
        ))
        };
        let mut groups: Vec<(Vec<String>, bool, &Block)> = Vec::new();
        let (mut values, mut default) = (Vec::new(), false);
        for case in cases {
            match case.value {
                naga::SwitchValue::I32(v) => values.push(format!(
                    "{sel} == {}",
                    if v < 0 {
                        format!("({v})")
                    } else {
                        v.to_string()
                    }
                )),
                naga::SwitchValue::Default => default = true,
                naga::SwitchValue::U32(_) => return Err(refuse("a switch on an unsigned integer")),
            }
            if case.fall_through {
                if !case.body.is_empty() {
                    return Err(refuse("a case that falls through into the next"));
                }
                continue;
            }
            groups.push((
                std::mem::take(&mut values),
                std::mem::take(&mut default),
                &case.body,
            ));
        }
        groups.sort_by_key(|g| g.1);
        let mut first = true;
        for (values, is_default, block) in groups {
            let statements: Vec<(&Statement, &naga::Span)> = block.span_iter().collect();
            let trimmed = match statements.last() {
                Some((Statement::Break, _)) => statements.len() - 1,
                _ => statements.len(),
            };
            // A `break` nested in an `if` of the case leaves the switch; one in a loop or a
            // nested switch is that statement's own.
            let nested_break = walk::find_statement(block, |s, _, around| {
                (matches!(s, Statement::Break)
                    && !around.is_empty()
                    && !around
                        .iter()
                        .any(|e| matches!(e.nested, walk::Nested::Body | walk::Nested::Case)))
                .then_some(())
            });
            let top_breaks = statements[..trimmed]
                .iter()
                .any(|(s, _)| matches!(s, Statement::Break));
            if top_breaks || nested_break.is_some() {
                return Err(refuse("a `break` out of the middle of a case"));
            }
            let head = match (is_default, first) {
                (true, true) => "{".to_owned(),
                (true, false) => "} else {".to_owned(),
                (false, true) => format!("if ({}) {{", values.join(" || ")),
                (false, false) => format!("}} else if ({}) {{", values.join(" || ")),
            };
            self.line(&head);
            self.indent += 1;
            for (statement, &span) in statements.into_iter().take(trimmed) {
                self.body.statement_span = span;
                self.statement(statement, span)?;
            }
            self.indent -= 1;
            first = false;
        }
        if !first {
            self.line("}");
        }
        Ok(())
    }
}
