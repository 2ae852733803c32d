"""Statements over lanes: control flow as masks, so every lane runs the same Python code.

The evaluator runs each statement for all lanes at once and keeps `mask`, the lanes still
executing at this point of the program. A branch runs with the lanes its condition selects
and the two halves are joined after it; a loop repeats while any lane is still inside; an
exit (`return`, `break`, `continue`, `discard`, `clip`) removes its lanes from `mask` and
records them where the construct it leaves will pick them up: the function frame (returned
lanes and the value each returned), the innermost loop or switch (broken and continued lanes),
or the evaluator (`killed`, discarded for the rest of the invocation). Expressions are
computed on every lane (a lane outside `mask` computes a value nobody keeps); only stores
look at the mask, as a GPU's inactive lanes in a diverged warp do.
"""

from __future__ import annotations

from dataclasses import field
from typing import Any

import numpy as np

from fxcompat import ast
from fxcompat.diagnostics import Code, FxError
from fxcompat.records import record
from fxcompat.reference.values import Mask, Value, select, truth, zeros
from fxcompat.typecheck import TypedModule
from fxcompat.typecheck.rules import constant_index
from fxcompat.types import Type

# Loops are unrolled per iteration in Python; one that runs longer than this is reported
# (fxc itself refuses loops it cannot bound beyond 1024 iterations in SM3). The bound is on
# all the iterations one run of a stage makes, loops inside loops (and in called functions)
# included: two nested loops of 60,000 would otherwise run 3.6 billion, each under the bound.
MAX_ITERATIONS = 1 << 16


@record
class Breakable:
    # A loop or switch around the statement being run: lanes that left it by break, and (loops
    # only) lanes that skipped the rest of this iteration by continue.
    is_loop: bool
    broken: Mask
    continued: Mask


@record
class Frame:
    # One call of a function: its locals and parameters by symbol id, the lanes that returned
    # and the value each returned, and the loops/switches open in it.
    env: dict[int, Value]
    returned: Mask
    result: Value | None
    breakables: list[Breakable] = field(default_factory=list)


class StatementRunner:
    """Runs statements with lane masks; `evaluator.Evaluator` adds expressions."""

    typed: TypedModule
    lanes: int
    float_dtype: Any
    mask: Mask
    killed: Mask
    frame: Frame
    iterations: int = 0  # loop iterations run so far by this stage, all loops together

    # ---- what the expression half provides

    def eval(self, node: Any) -> Value:
        raise NotImplementedError

    def initial_value(self, t: Type, init: Any) -> Value:
        raise NotImplementedError

    # ---- helpers

    def none(self) -> Mask:
        return np.zeros(self.lanes, dtype=bool)

    def condition(self, node: Any) -> Mask:
        return truth(self.eval(node), self.lanes)

    def run_block(self, stmts: tuple[Any, ...]) -> None:
        for stmt in stmts:
            if not self.mask.any():
                return
            self.execute(stmt)

    def execute(self, stmt: Any) -> None:
        method = getattr(self, "run_" + type(stmt).__name__, None)
        if method is None:
            raise FxError.at(
                Code.UNSUPPORTED,
                f"the reference renderer does not run {type(stmt).__name__} statements",
                stmt.span,
            )
        method(stmt)

    def _iterations(self, count: int, stmt: Any) -> int:
        """Count one more iteration of the loop `stmt`, which has run `count` so far, against
        the bound of one loop and of all loops of the stage together."""
        if count >= MAX_ITERATIONS:
            message = f"a loop ran more than {MAX_ITERATIONS} iterations in the reference renderer"
            raise FxError.at(Code.UNSUPPORTED, message, stmt.span)
        self.iterations += 1
        if self.iterations > MAX_ITERATIONS:
            message = (
                f"the loops of this shader ran more than {MAX_ITERATIONS} iterations in all "
                "(loops inside loops multiply) in the reference renderer"
            )
            raise FxError.at(Code.UNSUPPORTED, message, stmt.span)
        return count + 1

    # ---- statements

    def run_Block(self, stmt: ast.Block) -> None:
        self.run_block(stmt.stmts)

    def run_EmptyStmt(self, stmt: ast.EmptyStmt) -> None:
        return None

    def run_ExprStmt(self, stmt: ast.ExprStmt) -> None:
        self.eval(stmt.expr)

    def run_DeclStmt(self, stmt: ast.DeclStmt) -> None:
        for decl in stmt.decls:
            symbol = self.typed.symbol_of(decl)
            assert symbol is not None, decl.name
            # A fresh variable: lanes outside the mask never read it in this scope.
            self.frame.env[id(symbol)] = self.initial_value(symbol.type, decl.init)

    def run_Return(self, stmt: ast.Return) -> None:
        frame = self.frame
        if stmt.value is not None:
            value = self.eval(stmt.value)
            frame.result = value if frame.result is None else select(self.mask, value, frame.result)
        frame.returned = frame.returned | self.mask
        self.mask = self.none()

    def run_Discard(self, stmt: ast.Discard) -> None:
        self.kill(self.mask)

    def kill(self, lanes: Mask) -> None:
        """Discard `lanes` (of the current mask) for the rest of the invocation."""
        self.killed = self.killed | lanes
        self.mask = self.mask & ~lanes

    def run_Break(self, stmt: ast.Break) -> None:
        target = self.frame.breakables[-1]
        target.broken = target.broken | self.mask
        self.mask = self.none()

    def run_Continue(self, stmt: ast.Continue) -> None:
        loop = next(b for b in reversed(self.frame.breakables) if b.is_loop)
        loop.continued = loop.continued | self.mask
        self.mask = self.none()

    def run_If(self, stmt: ast.If) -> None:
        saved = self.mask
        cond = self.condition(stmt.cond)
        self.mask = saved & cond
        if self.mask.any():
            self.execute(stmt.then)
        alive = self.mask
        self.mask = saved & ~cond
        if stmt.otherwise is not None and self.mask.any():
            self.execute(stmt.otherwise)
        self.mask = alive | self.mask

    def _loop(self, stmt: Any, cond: Any, body: Any, step: Any, test_first: bool) -> None:
        loop = Breakable(True, self.none(), self.none())
        self.frame.breakables.append(loop)
        done = self.none()
        count = 0
        first = True
        while True:
            if cond is not None and (test_first or not first):
                alive = self.mask
                passed = self.condition(cond)
                done = done | (alive & ~passed)
                self.mask = alive & passed
            first = False
            if not self.mask.any():
                break
            count = self._iterations(count, stmt)
            self.execute(body)
            self.mask = self.mask | loop.continued
            loop.continued = self.none()
            if step is not None and self.mask.any():
                self.eval(step)
        self.frame.breakables.pop()
        self.mask = done | loop.broken

    def run_For(self, stmt: ast.For) -> None:
        if stmt.init is not None:
            self.execute(stmt.init)
        self._loop(stmt, stmt.cond, stmt.body, stmt.step, test_first=True)

    def run_While(self, stmt: ast.While) -> None:
        self._loop(stmt, stmt.cond, stmt.body, None, test_first=True)

    def run_DoWhile(self, stmt: ast.DoWhile) -> None:
        self._loop(stmt, stmt.cond, stmt.body, None, test_first=False)

    def run_Switch(self, stmt: ast.Switch) -> None:
        """Cases fall through as in C; `break` leaves the switch, `continue` the loop."""
        saved = self.mask
        selector = np.broadcast_to(np.asarray(self.eval(stmt.cond)), (self.lanes,))
        matches: list[Mask | None] = []
        for case in stmt.cases:
            if case.value is None:
                matches.append(None)
                continue
            label = constant_index(case.value)
            if label is None:
                raise FxError.at(
                    Code.UNSUPPORTED, "a case label must be an integer constant", case.value.span
                )
            matches.append(saved & (selector == label))
        taken = np.logical_or.reduce([m for m in matches if m is not None] or [self.none()])
        switch = Breakable(False, self.none(), self.none())
        self.frame.breakables.append(switch)
        falling = self.none()
        for case, match in zip(stmt.cases, matches, strict=True):
            entering = match if match is not None else saved & ~taken
            self.mask = falling | entering
            self.run_block(case.stmts)
            falling = self.mask
        self.frame.breakables.pop()
        has_default = any(m is None for m in matches)
        skipped = self.none() if has_default else saved & ~taken
        self.mask = falling | switch.broken | skipped

    def new_frame(self, result_type: Type | None) -> Frame:
        result = None if result_type is None else zeros(result_type, self.float_dtype)
        return Frame({}, self.none(), result)
