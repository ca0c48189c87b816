//! The calls of a sequence that take arrays, values or FMU states.

use super::*;

impl Case<'_> {
    /// `fmi2Get{Real,Integer,Boolean,String}` of known, unknown or mistyped references, or NULL arrays.
    pub(super) fn get(&mut self, input: &mut Input) -> Result<(), String> {
        let c = self.i.c;
        let kind = input.pick(&[Kind::Real, Kind::Real, Kind::Integer, Kind::Boolean, Kind::String]);
        let all = [Causality::Input, Causality::Output, Causality::Parameter];
        let own = self.vars_of(kind, &all);
        let other = if kind == Kind::Real { Kind::Integer } else { Kind::Real };
        let mode = input.below(6);
        let unknown = self.unknown_vr();
        // Mode 3 passes a NULL vr[], mode 4 a NULL value[], mode 5 no element at all.
        let mut vrs: Vec<u32> = match mode {
            0 if !own.is_empty() => (0..1 + input.below(4)).map(|_| input.pick(&own).vr).collect(),
            0 | 5 => vec![],
            1 | 4 => vec![unknown],
            2 => self.vars_of(other, &all).iter().take(1).map(|v| v.vr).collect(),
            _ => vec![unknown],
        };
        let n = vrs.len();
        let valid = n == 0 || (mode == 0 && n > 0);
        let vr_ptr = if mode == 3 || n == 0 { null() } else { vrs.as_mut_ptr().cast_const() };
        let mut reals = vec![f64::NAN; n];
        let mut ints = vec![0; n];
        let mut strings = vec![null(); n];
        let null_values = mode == 4 || n == 0;
        // SAFETY: arrays of n elements, or NULL where the case says so.
        let (name, s) = unsafe {
            match kind {
                Kind::Real => {
                    let v = if null_values { null_mut() } else { reals.as_mut_ptr() };
                    (Function::GetReal, f::fmi2GetReal(c, vr_ptr, n, v))
                }
                Kind::Integer => {
                    let v = if null_values { null_mut() } else { ints.as_mut_ptr() };
                    (Function::GetInteger, f::fmi2GetInteger(c, vr_ptr, n, v))
                }
                Kind::Boolean => {
                    let v = if null_values { null_mut() } else { ints.as_mut_ptr() };
                    (Function::GetBoolean, f::fmi2GetBoolean(c, vr_ptr, n, v))
                }
                Kind::String => {
                    let v = if null_values { null_mut() } else { strings.as_mut_ptr() };
                    (Function::GetString, f::fmi2GetString(c, vr_ptr, n, v))
                }
            }
        };
        let k = self.known;
        let uncertain = k.state == State::Error || (k.state == State::InitializationMode && k.perturbed);
        let expect = match (valid, uncertain && mode == 0) {
            (false, _) => Expect::Is(ERROR),
            (true, true) => Expect::OkOrError,
            (true, false) => Expect::Is(OK),
        };
        if self.call(name, expect, s)? == Some(OK) && mode == 0 {
            if let Some(x) = reals.iter().find(|x| !x.is_finite()).filter(|_| kind == Kind::Real) {
                return Err(format!("fmi2GetReal of {vrs:?} in state {} gave {x}", k.state.name()));
            }
        }
        Ok(())
    }

    /// Every output after initialization, as an importer reads them first: finite.
    pub(super) fn initial_outputs(&mut self) -> Result<(), String> {
        let outputs: Vec<u32> = self.vars_of(Kind::Real, &[Causality::Output]).iter().map(|v| v.vr).collect();
        let mut values = vec![f64::NAN; outputs.len()];
        // SAFETY: arrays of outputs.len() elements.
        let s = unsafe { f::fmi2GetReal(self.i.c, outputs.as_ptr(), outputs.len(), values.as_mut_ptr()) };
        if self.call(Function::GetReal, Expect::Is(OK), s)?.is_some() {
            if let Some((vr, x)) = outputs.iter().zip(&values).find(|(_, x)| !x.is_finite()) {
                return Err(format!("fmi2ExitInitializationMode succeeded with output {vr} = {x}"));
            }
        }
        Ok(())
    }

    /// `fmi2SetReal` of inputs and parameters with moderate, large, invalid or non-finite values,
    /// of outputs, unknown and mistyped references.
    pub(super) fn set_real(&mut self, input: &mut Input) -> Result<(), String> {
        let inputs = self.vars_of(Kind::Real, &[Causality::Input]);
        let params = self.vars_of(Kind::Real, &[Causality::Parameter]);
        let outputs = self.vars_of(Kind::Real, &[Causality::Output]);
        let state = self.known.state;
        let mode = input.below(10);
        // A tunable parameter after initialization: taken, or refused if not ahead of the time.
        let tuned = |v: &Var| v.tunable && state == State::StepComplete;
        let settable = |v: &Var| PARAMETER.contains(state) || tuned(v);
        let (vr, value, valid, perturbs, wild) = match mode {
            0..=2 => {
                let v = input.pick(&inputs);
                let x = (v.start + MODERATE * input.unit()).clamp(v.min, v.max);
                (v.vr, x, true, false, false)
            }
            3 => {
                let v = input.pick(&inputs);
                (v.vr, input.pick(&[v.min, v.max, 0.5 * (v.start + v.max)]), true, false, true)
            }
            4 => {
                let v = input.pick(&inputs);
                let x = input.pick(&[f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, v.max * 10.0 + 1.0]);
                (v.vr, x, false, false, false)
            }
            5 => {
                let v = input.pick(&params);
                let x = (v.start * (1.0 + 0.02 * input.unit())).clamp(v.min, v.max);
                (v.vr, x, settable(&v), true, false)
            }
            6 => {
                // Outside the declared range, or not finite where the range is unbounded.
                let v = input.pick(&params);
                let above = if v.max.is_finite() { v.max + 1.0 + v.max.abs() } else { f64::INFINITY };
                let below = if v.min.is_finite() { v.min - 1.0 - v.min.abs() } else { f64::NEG_INFINITY };
                (v.vr, input.pick(&[f64::NAN, above, below]), false, false, false)
            }
            7 if input.bool() => {
                // Within the declared range but of the wrong sign or an absurd size: rejected at
                // initialization, or else the machine's outputs must stay finite.
                let v = input.pick(&params);
                let x = input.pick(&[-v.start - 1.0, 1e-300, 1e300, -1e300]).clamp(v.min, v.max);
                (v.vr, x, settable(&v), true, false)
            }
            7 => (input.pick(&outputs).vr, 0.0, false, false, false),
            8 => (self.unknown_vr(), 0.0, false, false, false),
            _ => {
                let v = input.pick(&params);
                (v.vr, v.start, settable(&v), false, false)
            }
        };
        // An infinite bound makes the out-of-range choices non-finite: still invalid.
        let null_value = input.below(16) == 0;
        let p: *const f64 = if null_value { null() } else { &value };
        // SAFETY: one reference and one value, or NULL.
        let s = unsafe { f::fmi2SetReal(self.i.c, &vr, 1, p) };
        let refusable = params.iter().any(|v| v.vr == vr && tuned(v));
        let expect = match (valid && !null_value, refusable) {
            (true, true) => Expect::OkOrRefused,
            (true, false) => Expect::Is(OK),
            (false, _) => Expect::Is(ERROR),
        };
        if self.call(Function::SetReal, expect, s)?.is_some() {
            self.known.perturbed |= perturbs;
            self.known.wild |= wild;
        }
        Ok(())
    }

    /// `fmi2SetInteger`, `fmi2SetBoolean` and `fmi2SetString` of the discrete parameters.
    pub(super) fn set_discrete(&mut self, input: &mut Input) -> Result<(), String> {
        let state = self.known.state;
        let kind = input.pick(&[Kind::Integer, Kind::Boolean, Kind::String]);
        let own = self.vars_of(kind, &[Causality::Parameter]);
        let (vr, value, in_range) = match (own.is_empty(), input.below(4)) {
            (true, _) | (false, 0) => (self.unknown_vr(), 1, false),
            (false, _) => {
                let v = input.pick(&own);
                let value = input.pick(&[v.min as c_int, v.max as c_int, v.start as c_int, v.max as c_int + 5, -3]);
                let in_range = kind == Kind::Boolean || (v.min..=v.max).contains(&f64::from(value));
                (v.vr, value, in_range)
            }
        };
        let ok = in_range && PARAMETER.contains(state);
        let (name, s) = match kind {
            // SAFETY: one reference and one value.
            Kind::Integer => (Function::SetInteger, unsafe { f::fmi2SetInteger(self.i.c, &vr, 1, &value) }),
            // SAFETY: as above.
            Kind::Boolean => (Function::SetBoolean, unsafe { f::fmi2SetBoolean(self.i.c, &vr, 1, &value) }),
            // SAFETY: one reference and one string.
            _ => (Function::SetString, unsafe { f::fmi2SetString(self.i.c, &vr, 1, &c"text".as_ptr()) }),
        };
        if self.call(name, Expect::Is(if ok { OK } else { ERROR }), s)?.is_some() {
            self.known.perturbed = true;
        }
        Ok(())
    }

    /// `fmi2GetFMUstate` into NULL, one of ours (overwritten), a freed or a foreign handle.
    pub(super) fn get_state(&mut self, input: &mut Input) -> Result<(), String> {
        let (mut h, recorded) = self.handle(input);
        let given = h;
        let null_arg = input.below(16) == 0;
        let p: *mut Handle = if null_arg { null_mut() } else { &mut h };
        // SAFETY: a pointer to a handle, or NULL; the handle is looked up, never followed.
        let s = unsafe { f::fmi2GetFMUstate(self.i.c, p) };
        let recorded_now = self.known;
        if self.call(Function::GetFmuState, Expect::Is(if null_arg { ERROR } else { OK }), s)?.is_some() {
            if recorded.is_some() && h != given {
                return Err(format!("fmi2GetFMUstate did not overwrite the live state {given:?}: gave {h:?}"));
            }
            if recorded.is_none() && (h.is_null() || self.handles.get(&(h as usize)).is_some_and(Option::is_some)) {
                return Err(format!("fmi2GetFMUstate gave {h:?}, which is NULL or already live"));
            }
            self.handles.insert(h as usize, Some(recorded_now));
        }
        Ok(())
    }

    /// `fmi2SerializedFMUstateSize` and `fmi2SerializeFMUstate` with right and wrong sizes.
    pub(super) fn serialize(&mut self, input: &mut Input) -> Result<(), String> {
        let (h, recorded) = self.handle(input);
        let mut size = usize::MAX;
        // SAFETY: an output argument; the handle is looked up, never followed.
        let s = unsafe { f::fmi2SerializedFMUstateSize(self.i.c, h, &mut size) };
        let expect = Expect::Is(if recorded.is_some() { OK } else { ERROR });
        if self.call(Function::SerializedFmuStateSize, expect, s)?.is_none() || recorded.is_none() {
            return Ok(());
        }
        let (given, null_buffer) = match input.below(8) {
            0 => (size + 1, false),
            1 => (size - 1, false),
            2 => (size, true),
            _ => (size, false),
        };
        let mut buffer = vec![0u8; given];
        let p: *mut c_char = if null_buffer { null_mut() } else { buffer.as_mut_ptr().cast() };
        // SAFETY: a buffer of `given` bytes, or NULL.
        let s = unsafe { f::fmi2SerializeFMUstate(self.i.c, h, p, given) };
        let ok = given == size && !null_buffer;
        if self.call(Function::SerializeFmuState, Expect::Is(if ok { OK } else { ERROR }), s)?.is_some() {
            self.serialized.push((buffer, recorded.expect("a live handle")));
        }
        Ok(())
    }

    /// `fmi2DeSerializeFMUstate` of serialized bytes, flipped, truncated or random bytes, or NULL.
    pub(super) fn deserialize(&mut self, input: &mut Input) -> Result<(), String> {
        let (mut h, _) = self.handle(input);
        let pool = self.serialized.len();
        let (bytes, recorded, null_bytes) = match input.below(8) {
            0..=2 if pool > 0 => {
                let (b, k) = self.serialized[input.below(pool)].clone();
                (b, Some(k), false)
            }
            3 if pool > 0 => {
                let mut b = self.serialized[input.below(pool)].0.clone();
                let at = usize::from(u16::from_le_bytes([input.byte(), input.byte()])) % b.len();
                b[at] ^= 1 << input.below(8);
                (b, None, false)
            }
            4 if pool > 0 => {
                let b = &self.serialized[input.below(pool)].0;
                let keep = usize::from(u16::from_le_bytes([input.byte(), input.byte()])) % b.len();
                (b[..keep].to_vec(), None, false)
            }
            5 => (vec![0u8; 4], None, true),
            _ => {
                let n = input.below(64);
                ((0..n).map(|_| input.byte()).collect(), None, false)
            }
        };
        let p: *const c_char = if null_bytes { null() } else { bytes.as_ptr().cast() };
        // SAFETY: `bytes.len()` bytes or NULL, and an output argument.
        let s = unsafe { f::fmi2DeSerializeFMUstate(self.i.c, p, bytes.len(), &mut h) };
        let expect = Expect::Is(if recorded.is_some() { OK } else { ERROR });
        if self.call(Function::DeSerializeFmuState, expect, s)?.is_some() {
            if h.is_null() {
                return Err("fmi2DeSerializeFMUstate returned fmi2OK and a NULL state".into());
            }
            self.handles.insert(h as usize, recorded);
        }
        Ok(())
    }

    /// `fmi2SetRealInputDerivatives` of first and other orders, finite and not, of inputs and not.
    pub(super) fn input_derivative(&mut self, input: &mut Input) -> Result<(), String> {
        let inputs = self.vars_of(Kind::Real, &[Causality::Input]);
        let outputs = self.vars_of(Kind::Real, &[Causality::Output]);
        let (vr, is_input) =
            if input.below(6) == 0 { (input.pick(&outputs).vr, false) } else { (input.pick(&inputs).vr, true) };
        let order: c_int = input.pick(&[1, 1, 1, 0, 2]);
        let rate = input.pick(&[0.0, 1.0, -10.0, f64::NAN]);
        // SAFETY: one reference, order and value.
        let s = unsafe { f::fmi2SetRealInputDerivatives(self.i.c, &vr, 1, &order, &rate) };
        let ok = is_input && order == 1 && rate.is_finite();
        if self.call(Function::SetRealInputDerivatives, Expect::Is(if ok { OK } else { ERROR }), s)?.is_some() {
            self.known.wild |= rate != 0.0;
        }
        Ok(())
    }

    /// `fmi2DoStep` from now or elsewhere, with valid, zero, negative, non-finite and too long steps.
    /// A `sane` step starts now and has a valid size, as an importer's would.
    pub(super) fn do_step(&mut self, input: &mut Input, sane: bool) -> Result<(), String> {
        let k = self.known;
        let elsewhere = !sane && input.below(10) == 0;
        let t = if elsewhere { input.pick(&[k.now + 0.5, k.now - 1e-3, f64::NAN]) } else { k.now };
        let mut h = if sane {
            input.pick(&[1e-3, 2e-3, 5e-3, 1e-4])
        } else {
            input.pick(&[1e-3, 2e-3, 5e-3, 1e-4, 0.0, -1e-3, f64::NAN, f64::INFINITY, 1e3])
        };
        if h == 1e3 && k.stop.is_none() {
            h = 1e-3; // a step of 1000 s is only made where the stop time rejects it
        }
        let valid_h = h.is_finite() && h > 0.0;
        let end = k.now + h;
        let near_stop = k.stop.is_some_and(|s| (end - s).abs() < 1e-9);
        let past_stop = k.stop.is_some_and(|s| end > s);
        let steps = valid_h && !elsewhere && !past_stop && k.state == State::StepComplete;
        if steps && self.simulated + h > MAX_SIMULATED {
            return Ok(()); // the case has simulated enough
        }
        let expect = if !valid_h || elsewhere || (past_stop && !near_stop) {
            Expect::Is(ERROR)
        } else if near_stop || k.perturbed || k.wild {
            Expect::OkOrError
        } else {
            Expect::Is(OK)
        };
        // SAFETY: a live instance.
        let s = unsafe { f::fmi2DoStep(self.i.c, t, h, c_int::from(input.bool())) };
        if self.call(Function::DoStep, expect, s)?.is_some() {
            self.known.now = end;
            self.simulated += h;
        }
        Ok(())
    }

    /// The five `fmi2Get*Status` functions with every kind, and NULL outputs.
    pub(super) fn status(&mut self, input: &mut Input) -> Result<(), String> {
        let c = self.i.c;
        let kind: c_int = input.pick(&[0, 1, 2, 3, 7]);
        let null_out = input.below(8) == 0;
        let (mut int, mut real, mut string) = (-1, f64::NAN, null());
        let pi = status_ptr(&mut int, null_out);
        let pr: *mut f64 = if null_out { null_mut() } else { &mut real };
        let ps: *mut *const c_char = if null_out { null_mut() } else { &mut string };
        let which = input.below(5);
        // SAFETY: output arguments, or NULL.
        let (name, s, answered) = unsafe {
            match which {
                0 => (Function::GetStatus, f::fmi2GetStatus(c, kind, pi), false),
                1 => (Function::GetIntegerStatus, f::fmi2GetIntegerStatus(c, kind, pi), false),
                2 => (Function::GetStringStatus, f::fmi2GetStringStatus(c, kind, ps), false),
                3 => (Function::GetRealStatus, f::fmi2GetRealStatus(c, kind, pr), kind == 2),
                _ => (Function::GetBooleanStatus, f::fmi2GetBooleanStatus(c, kind, pi), kind == 3),
            }
        };
        let expect = Expect::Is(if null_out {
            ERROR
        } else if answered {
            OK
        } else {
            DISCARD
        });
        let now = self.known.now;
        if self.call(name, expect, s)? == Some(OK) {
            if which == 3 && (real - now).abs() > 1e-9 * now.abs().max(1.0) {
                return Err(format!("fmi2GetRealStatus(fmi2LastSuccessfulTime) = {real}, expected {now}"));
            }
            if which == 4 && int != 0 {
                return Err(format!("fmi2GetBooleanStatus(fmi2Terminated) = {int}: the slave never ends a run"));
            }
        }
        Ok(())
    }

    /// A function called with a NULL component: fmi2Error, and no instance changes.
    pub(super) fn null_component(&mut self, input: &mut Input) -> Result<(), String> {
        let c = null_mut();
        // SAFETY: a NULL component is checked before anything else is read.
        let s = unsafe {
            match input.below(6) {
                0 => f::fmi2DoStep(c, 0.0, 1e-3, 0),
                1 => f::fmi2Reset(c),
                2 => f::fmi2GetReal(c, &1, 1, &mut 0.0),
                3 => f::fmi2SetFMUstate(c, FOREIGN),
                4 => f::fmi2DeSerializeFMUstate(c, c"x".as_ptr(), 1, &mut null_mut()),
                _ => f::fmi2SetDebugLogging(c, 1, 0, null()),
            }
        };
        if s != ERROR {
            return Err(format!("a call with a NULL component returned {s}"));
        }
        let messages = self.i.take_messages();
        if !messages.is_empty() {
            return Err(format!("a call with a NULL component logged to an instance: {messages:?}"));
        }
        // SAFETY: NULL is ignored by fmi2FreeInstance.
        unsafe { f::fmi2FreeInstance(c) };
        Ok(())
    }
}
