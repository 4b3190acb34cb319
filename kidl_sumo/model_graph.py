"""A model file is code: the operators its graph may use, checked before it ever runs.

A car-following model is a pure tensor function of ``[v, s, dv]``: arithmetic, activations,
linear layers, shape and dtype handling, control flow and constants. Anything else (reading
files, touching storages, processes, threads, Python callbacks, RPC, operators this list does
not know) is refused at load with the operator's name, unless the caller trusts the file.

Both formats are walked in full: a TorchScript module's every method of every submodule, with
calls inlined and nested blocks (``if``/``loop`` bodies) entered; a ``torch.export`` program's
every graph module (higher-order operators' subgraphs included). Nothing here runs the model.
"""
from __future__ import annotations

from typing import Any, Iterator

_MATH = """
abs absolute acos acosh add addcdiv addcmul addmm addmv addbmm baddbmm asin asinh atan atan2
atanh bmm ceil clamp clamp_max clamp_min clip cos cosh cumprod cumsum deg2rad diff div
divide dot erf erfc exp exp2 expm1 float_power floor floor_divide fmax fmin fmod frac hypot
lerp log log10 log1p log2 logaddexp logaddexp2 logit matmul maximum minimum mm mul multiply
mv nan_to_num neg negative outer pow rad2deg reciprocal remainder round rsqrt rsub sgn sign
signbit sin sinc sinh sqrt square sub subtract tan tanh true_divide trunc xlogy
max min amax amin aminmax argmax argmin sum mean nansum nanmean prod std var std_mean
var_mean norm linalg_norm linalg_vector_norm frobenius_norm logsumexp cummax cummin
eq ne lt le gt ge equal isclose isfinite isinf isnan isneginf isposinf isreal
logical_and logical_or logical_not logical_xor bitwise_and bitwise_or bitwise_not
bitwise_xor where masked_fill masked_select any all heaviside
"""
_NN = """
linear bilinear relu relu6 leaky_relu prelu rrelu elu selu celu gelu silu mish softplus
softsign softshrink hardshrink tanhshrink hardtanh hardsigmoid hardswish sigmoid
log_sigmoid logsigmoid softmax log_softmax _softmax _log_softmax glu threshold layer_norm
native_layer_norm batch_norm native_batch_norm _native_batch_norm_legit_no_training
group_norm instance_norm rms_norm dropout feature_dropout alpha_dropout
feature_alpha_dropout native_dropout embedding _addmm_activation
"""
_SHAPE = """
cat concat concatenate stack hstack vstack dstack column_stack chunk split split_with_sizes
tensor_split unbind select slice narrow index index_select gather take take_along_dim
expand expand_as broadcast_to broadcast_tensors reshape view view_as _unsafe_view flatten
unflatten squeeze unsqueeze permute transpose t swapaxes movedim flip roll repeat tile
repeat_interleave contiguous clone detach alias lift_fresh lift_fresh_copy to _to_copy
type_as size sym_size sym_numel sym_stride numel dim stride is_floating_point
zeros zeros_like ones ones_like full full_like empty empty_like new_zeros new_ones new_full
new_empty scalar_tensor tensor as_tensor arange linspace logspace eye tril triu diag
diagonal diag_embed sort argsort topk searchsorted bucketize nonzero count_nonzero
copy fill zero _assert_tensor_metadata _assert_scalar _assert_async
sym_constrain_range sym_constrain_range_for_size _functional_sym_constrain_range
_functional_sym_constrain_range_for_size item _local_scalar_dense _shape_as_tensor
"""
_SCALAR = """
Int Float Bool Complex ScalarImplicit FloatImplicit IntImplicit ComplexImplicit
__getitem__ __is__ __isnot__ __not__ __and__ __or__ __xor__ __contains__ __round_to_zero_floordiv
len append list format floordiv __upsample_nearest dict str mathremainder __range_length
__derive_index sqrt_int _set_item __interpolate __lshift__ __rshift__ __iand__ __ior__
"""
_PRIM = """
Constant GetAttr ListConstruct ListUnpack TupleConstruct TupleUnpack TupleIndex
DictConstruct If Loop NumToTensor dtype device shape layout requires_grad unchecked_cast
RaiseException Uninitialized min max abs isinstance is_cuda is_cpu is_mps is_xpu is_meta
is_sparse is_quantized is_nested data grad AutogradZero AutogradAllZero AutogradAdd
BroadcastSizes ConstantChunk TypeCheck RequiresGradCheck Return Enter Exit EnumValue EnumName
tolist type StringIndex
"""
_BUILTINS = """
_operator.getitem _operator.add _operator.sub _operator.mul _operator.floordiv
_operator.truediv _operator.mod _operator.neg _operator.pow _operator.eq _operator.ne
_operator.lt _operator.le _operator.gt _operator.ge _operator.and_ _operator.or_
_operator.not_ math.sqrt math.ceil math.floor torch.sym_float torch.sym_int torch.sym_max
torch.sym_min torch.sym_not torch.sym_sqrt torch.sym_ite
torch._sym_sqrt torch.fx.experimental.sym_node.sym_sqrt
"""

ALLOWED_OPS: frozenset[str] = frozenset(
    [f"aten::{n}" for n in (_MATH + _NN + _SHAPE + _SCALAR).split()]
    + [f"prim::{n}" for n in _PRIM.split()] + _BUILTINS.split())
"""Operators a car-following model may use (aten math/activation/linear/shape/scalar ops,
prim control flow and constants, the builtins ``torch.export`` writes for symbolic sizes).
In-place forms (``aten::add_``) of allowed operators are allowed too."""

NEVER_IN_PLACE = frozenset({"aten::set_", "aten::resize_", "aten::share_memory_",
                            "aten::record_stream", "aten::detach_"})
"""In-place forms refused even though the out-of-place name is allowed."""


def op_allowed(name: str) -> bool:
    """Whether operator ``name`` (``aten::add``, ``prim::If``, ``_operator.getitem``) may run."""
    if name in ALLOWED_OPS:
        return True
    if name.endswith("_") and not name.endswith("__") and name not in NEVER_IN_PLACE:
        return name[:-1] in ALLOWED_OPS
    return False


def _block_ops(block: Any, where: str) -> Iterator[tuple[str, str]]:
    for node in block.nodes():
        yield node.kind(), where
        for sub in node.blocks():
            yield from _block_ops(sub, where)
        # fork/closure/fusion subgraphs are attributes, not blocks
        for attr in node.attributeNames():
            if node.kindOf(attr) == "g":
                yield from _block_ops(node.g(attr), where)


def torchscript_ops(module: Any) -> Iterator[tuple[str, str]]:
    """(operator, method) of every node of every method of ``module`` and its submodules."""
    for sub_name, sub in [("", module), *module.named_modules()]:
        for meth in sub._c._method_names():
            fn = getattr(sub, meth, None)
            graph = getattr(fn, "inlined_graph", None)
            if graph is None:  # not a script method (should not happen): walk the raw graph
                graph = sub._c._get_method(meth).graph
            yield from _block_ops(graph, f"{sub_name + '.' if sub_name else ''}{meth}")


def _target_name(target: Any) -> str:
    schema = getattr(target, "_schema", None)
    if schema is not None:  # OpOverload: aten::add (overload dropped)
        return str(schema.name)
    name = getattr(target, "name", None)
    if callable(name) and hasattr(target, "_name"):  # higher-order operator, e.g. cond
        return f"higher_order::{target._name}"
    return f"{getattr(target, '__module__', '?')}.{getattr(target, '__name__', repr(target))}"


def export_ops(program: Any) -> Iterator[tuple[str, str]]:
    """(operator, graph) of every call in a ``torch.export`` program and its subgraphs."""
    import torch.fx

    for gm_name, gm in program.graph_module.named_modules():
        if not isinstance(gm, torch.fx.GraphModule):
            continue
        for node in gm.graph.nodes:
            if node.op == "call_function":
                yield _target_name(node.target), gm_name or "forward"
            elif node.op in ("call_method", "call_module"):
                yield f"fx::{node.op}:{node.target}", gm_name or "forward"


def refused_ops(ops: Iterator[tuple[str, str]]) -> dict[str, str]:
    """Operators not allowed, each with the first method/graph that uses it."""
    out: dict[str, str] = {}
    for name, where in ops:
        if not op_allowed(name) and name not in out:
            out[name] = where
    return out


def has_setstate(code_sources: list[str]) -> bool:
    """Whether the archive's TorchScript code defines ``__setstate__`` (run by ``jit.load``)."""
    return any("__setstate__" in src for src in code_sources)


__all__ = ["ALLOWED_OPS", "NEVER_IN_PLACE", "op_allowed", "torchscript_ops", "export_ops",
           "refused_ops", "has_setstate"]
