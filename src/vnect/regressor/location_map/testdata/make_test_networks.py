#!/usr/bin/python3
"""Writes the location-map networks the tests and the benchmark use, in Caffe and ONNX form.

Usage: make_test_networks.py OUT_DIR [--benchmark]

* planted.{onnx,prototxt,caffemodel}: outputs fixed maps whatever the input: per joint a Gaussian
  heatmap at a known sub-cell position and linear-ramp location maps whose value at that position
  is a known 3D point (decimetres). planted_truth.json holds the answers.
* colour.{onnx,prototxt,caffemodel}: a per-pixel colour classifier (two 1x1 convolutions), an
  8x8 average pool and a 3x3 blur: heatmap j responds to pixels of colour code j
  (colour_codes.json), so frames with coloured blobs at joint positions give heatmap maxima there.
  X, Y, Z are separate output blobs and come out zero.
* mismatched.{prototxt,caffemodel}: a caffemodel whose weights do not fit the prototxt.
* with --benchmark, vnect_shape.{prototxt,caffemodel}: the paper's network shape (ResNet50 to res4f,
  then the Fig. 5 head as the public ports of the release read it) with random weights.

Caffe weights are written in protobuf wire format by hand (no caffe_pb2 is needed); ONNX through
the `onnx` package (Debian python3-onnx).
"""
import json
import math
import os
import struct
import sys

import numpy as np
import onnx
from onnx import TensorProto, helper, numpy_helper

JOINTS = ["head_top", "neck", "r_shoulder", "r_elbow", "r_wrist", "l_shoulder", "l_elbow",
          "l_wrist", "r_hip", "r_knee", "r_ankle", "l_hip", "l_knee", "l_ankle", "pelvis",
          "spine", "head", "r_hand", "l_hand", "r_toe", "l_toe"]
J = len(JOINTS)
INPUT = 368
MAP = INPUT // 8


# --- protobuf wire format (caffe.proto: NetParameter, LayerParameter, BlobProto, BlobShape) ---
def varint(n):
    out = bytearray()
    while True:
        b = n & 0x7F
        n >>= 7
        if n:
            out.append(b | 0x80)
        else:
            out.append(b)
            return bytes(out)


def field_bytes(number, payload):
    return varint(number << 3 | 2) + varint(len(payload)) + payload


def blob_proto(array):
    array = np.ascontiguousarray(array, dtype="<f4")
    shape = field_bytes(1, b"".join(varint(int(d)) for d in array.shape))  # BlobShape.dim, packed
    return field_bytes(7, shape) + field_bytes(5, array.tobytes())  # BlobProto.shape, .data


def layer_proto(name, type_name, blobs):
    out = field_bytes(1, name.encode()) + field_bytes(2, type_name.encode())
    for b in blobs:
        out += field_bytes(7, blob_proto(b))  # LayerParameter.blobs
    return out


def write_caffemodel(path, layers):
    """layers: list of (name, type, [arrays])."""
    data = b"".join(field_bytes(100, layer_proto(*l)) for l in layers)  # NetParameter.layer
    with open(path, "wb") as f:
        f.write(data)


def prototxt_input(name="data", size=INPUT):
    return ('name: "test"\nlayer { name: "%s" type: "Input" top: "%s" '
            'input_param { shape { dim: 1 dim: 3 dim: %d dim: %d } } }\n' % (name, name, size, size))


def caffe_layer(name, type_name, bottom, params=""):
    return 'layer { name: "%s" type: "%s" bottom: "%s" top: "%s" %s }\n' % (
        name, type_name, bottom, name, params)


def write_description(path, fmt, weights, outputs, network=None, **extra):
    d = {"name": os.path.splitext(os.path.basename(path))[0], "format": fmt, "weights": weights,
         "input": {"blob": "data", "width": INPUT, "height": INPUT, "channel_order": "bgr",
                   "scale": 1.0 / 255.0, "offset": -0.4, "pad_pixel": 0},
         "outputs": outputs, "stride": 8, "location_unit_mm": 100.0, "joints": JOINTS,
         "root_joint": "pelvis"}
    if network:
        d["network"] = network
    d.update(extra)
    with open(path, "w") as f:
        json.dump(d, f, indent=2)


def onnx_model(nodes, inits, out_name, out_channels, out_size):
    graph = helper.make_graph(
        nodes, "test",
        [helper.make_tensor_value_info("data", TensorProto.FLOAT, [1, 3, INPUT, INPUT])],
        [helper.make_tensor_value_info(out_name, TensorProto.FLOAT,
                                       [1, out_channels, out_size, out_size])],
        [numpy_helper.from_array(np.asarray(v, np.float32), k) for k, v in inits.items()])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
    model.ir_version = 6
    onnx.checker.check_model(model)
    return model


# --- planted: maps independent of the input ---
def planted_maps():
    u, v = np.meshgrid(np.arange(MAP, dtype=np.float64), np.arange(MAP, dtype=np.float64))
    maps = np.zeros((4 * J, MAP, MAP))
    truth = []
    rng = np.random.default_rng(5)
    for j in range(J):
        # Sub-cell peak positions spread over the map, 3+ cells from the edge; sigma 1.5 cells.
        cu = 4.0 + (j % 7) * 6.0 + rng.uniform(-0.45, 0.45)
        cv = 5.0 + (j // 7) * 14.0 + rng.uniform(-0.45, 0.45)
        amplitude = rng.uniform(0.6, 1.0)
        maps[j] = amplitude * np.exp(-((u - cu) ** 2 + (v - cv) ** 2) / (2 * 1.5 ** 2))
        xyz = rng.uniform(-9.0, 9.0, 3)  # decimetres
        for c in range(3):
            gu, gv = rng.uniform(-0.3, 0.3, 2)  # A ramp: reading the wrong cell gives a wrong value.
            maps[(c + 1) * J + j] = xyz[c] + gu * (u - cu) + gv * (v - cv)
        truth.append({"joint": JOINTS[j], "cell": [cu, cv], "input_px": [(cu + 0.5) * 8, (cv + 0.5) * 8],
                      "confidence": float(amplitude), "location": xyz.tolist()})
    return maps.astype(np.float32), truth


def write_planted(out):
    maps, truth = planted_maps()
    with open(os.path.join(out, "planted_truth.json"), "w") as f:
        json.dump({"input_size": INPUT, "joints": truth}, f, indent=1)
    ones_w = np.zeros((1, 3, 1, 1), np.float32)
    ones_b = np.ones((1,), np.float32)
    deconv_w = maps.reshape(1, 4 * J, MAP, MAP)  # (in=1, out=84, kH, kW), Caffe and ONNX alike
    # Caffe: Input -> 1x1 conv (weights 0, bias 1) -> global average (=1) -> 46x46 deconvolution.
    proto = prototxt_input()
    proto += caffe_layer("ones", "Convolution", "data",
                         "convolution_param { num_output: 1 kernel_size: 1 }")
    proto += caffe_layer("one", "Pooling", "ones", "pooling_param { pool: AVE global_pooling: true }")
    proto += caffe_layer("res5c_branch2c", "Deconvolution", "one",
                         "convolution_param { num_output: %d kernel_size: %d bias_term: false }"
                         % (4 * J, MAP))
    with open(os.path.join(out, "planted.prototxt"), "w") as f:
        f.write(proto)
    write_caffemodel(os.path.join(out, "planted.caffemodel"),
                     [("ones", "Convolution", [ones_w, ones_b]),
                      ("res5c_branch2c", "Deconvolution", [deconv_w])])
    nodes = [helper.make_node("Conv", ["data", "ones_w", "ones_b"], ["ones"], kernel_shape=[1, 1]),
             helper.make_node("GlobalAveragePool", ["ones"], ["one"]),
             helper.make_node("ConvTranspose", ["one", "deconv_w"], ["res5c_branch2c"],
                              kernel_shape=[MAP, MAP])]
    model = onnx_model(nodes, {"ones_w": ones_w, "ones_b": ones_b, "deconv_w": deconv_w},
                       "res5c_branch2c", 4 * J, MAP)
    onnx.save(model, os.path.join(out, "planted.onnx"))
    outputs = {"blob": "res5c_branch2c", "layout": "hxyz"}
    write_description(os.path.join(out, "planted_caffe.json"), "caffe", "planted.caffemodel",
                      outputs, network="planted.prototxt")
    write_description(os.path.join(out, "planted_onnx.json"), "onnx", "planted.onnx", outputs)


# --- colour: heatmap j = ReLU(1 - kappa * |p - code_j|_1), p = pixel/255 in [0, 1]^3 ---
KAPPA = 5.0  # Codes differ by >= 0.2 in L1 even when darkened: no cross-talk between joints.
LEVELS = [i / 5.0 for i in range(6)]


def colour_codes():
    codes = [(a / 5.0, b / 5.0, (5 - a - b) / 5.0) for a in range(6) for b in range(6 - a)]
    assert len(codes) == J
    return codes


def write_colour(out):
    codes = colour_codes()
    with open(os.path.join(out, "colour_codes.json"), "w") as f:
        json.dump({"kappa": KAPPA, "codes_bgr": codes}, f, indent=1)
    hidden = 3 * len(LEVELS) * 2
    w1 = np.zeros((hidden, 3, 1, 1), np.float32)
    b1 = np.zeros((hidden,), np.float32)
    index = {}
    for k in range(3):
        for li, level in enumerate(LEVELS):
            up, down = 2 * (k * len(LEVELS) + li), 2 * (k * len(LEVELS) + li) + 1
            # Network input q = p - 0.4; ReLU(p - level) and ReLU(level - p) sum to |p - level|.
            w1[up, k] = 1.0
            b1[up] = 0.4 - level
            w1[down, k] = -1.0
            b1[down] = level - 0.4
            index[(k, li)] = (up, down)
    w2 = np.zeros((J, hidden, 1, 1), np.float32)
    b2 = np.zeros((J,), np.float32)
    for j, code in enumerate(codes):
        b2[j] = 1.0
        for k in range(3):
            li = int(round(code[k] * 5))
            for unit in index[(k, li)]:
                w2[j, unit] = -KAPPA
    # A 3x3 binomial blur per channel after the pooling, so that peaks span a few cells as a
    # trained network's do.
    binomial = np.outer([1, 2, 1], [1, 2, 1]) / 16.0
    smooth = np.tile(binomial, (J, 1, 1, 1)).astype(np.float32)
    # X, Y, Z as separate blobs (the other output layout): 1x1 convolutions of the heatmaps with
    # zero weights, so they come out zero (tests inject their own).
    zero = np.zeros((J, J, 1, 1), np.float32)
    proto = prototxt_input()
    proto += caffe_layer("hidden", "Convolution", "data",
                         "convolution_param { num_output: %d kernel_size: 1 }" % hidden)
    proto += 'layer { name: "hidden_relu" type: "ReLU" bottom: "hidden" top: "hidden" }\n'
    proto += caffe_layer("score", "Convolution", "hidden",
                         "convolution_param { num_output: %d kernel_size: 1 }" % J)
    proto += 'layer { name: "score_relu" type: "ReLU" bottom: "score" top: "score" }\n'
    proto += caffe_layer("pooled", "Pooling", "score",
                         "pooling_param { pool: AVE kernel_size: 8 stride: 8 }")
    proto += caffe_layer("heatmaps", "Convolution", "pooled",
                         "convolution_param { num_output: %d kernel_size: 3 pad: 1 group: %d "
                         "bias_term: false }" % (J, J))
    for axis in "xyz":
        proto += caffe_layer(axis, "Convolution", "heatmaps",
                             "convolution_param { num_output: %d kernel_size: 1 bias_term: false }"
                             % J)
    with open(os.path.join(out, "colour.prototxt"), "w") as f:
        f.write(proto)
    write_caffemodel(os.path.join(out, "colour.caffemodel"),
                     [("hidden", "Convolution", [w1, b1]), ("score", "Convolution", [w2, b2]),
                      ("heatmaps", "Convolution", [smooth])] +
                     [(axis, "Convolution", [zero]) for axis in "xyz"])
    nodes = [helper.make_node("Conv", ["data", "w1", "b1"], ["hidden"], kernel_shape=[1, 1]),
             helper.make_node("Relu", ["hidden"], ["hidden_relu"]),
             helper.make_node("Conv", ["hidden_relu", "w2", "b2"], ["score"], kernel_shape=[1, 1]),
             helper.make_node("Relu", ["score"], ["score_relu"]),
             helper.make_node("AveragePool", ["score_relu"], ["pooled"], kernel_shape=[8, 8],
                              strides=[8, 8]),
             helper.make_node("Conv", ["pooled", "smooth"], ["heatmaps"], kernel_shape=[3, 3],
                              pads=[1, 1, 1, 1], group=J)]
    nodes += [helper.make_node("Conv", ["heatmaps", "zero"], [axis], kernel_shape=[1, 1])
              for axis in "xyz"]
    graph = helper.make_graph(
        nodes, "colour",
        [helper.make_tensor_value_info("data", TensorProto.FLOAT, [1, 3, INPUT, INPUT])],
        [helper.make_tensor_value_info(n, TensorProto.FLOAT, [1, J, MAP, MAP])
         for n in ("heatmaps", "x", "y", "z")],
        [numpy_helper.from_array(np.asarray(v, np.float32), k) for k, v in
         {"w1": w1, "b1": b1, "w2": w2, "b2": b2, "smooth": smooth, "zero": zero}.items()])
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
    model.ir_version = 6
    onnx.checker.check_model(model)
    onnx.save(model, os.path.join(out, "colour.onnx"))
    outputs = {"heatmaps": "heatmaps", "x": "x", "y": "y", "z": "z"}
    write_description(os.path.join(out, "colour_caffe.json"), "caffe", "colour.caffemodel",
                      outputs, network="colour.prototxt")
    write_description(os.path.join(out, "colour_onnx.json"), "onnx", "colour.onnx", outputs)


def write_mismatched(out):
    # The planted prototxt with a deconvolution of the wrong size in the caffemodel.
    with open(os.path.join(out, "planted.prototxt")) as f:
        proto = f.read()
    with open(os.path.join(out, "mismatched.prototxt"), "w") as f:
        f.write(proto)
    write_caffemodel(os.path.join(out, "mismatched.caffemodel"),
                     [("ones", "Convolution", [np.zeros((1, 3, 1, 1)), np.ones(1)]),
                      ("res5c_branch2c", "Deconvolution", [np.zeros((1, 4 * J, 7, 7))])])
    write_description(os.path.join(out, "mismatched.json"), "caffe", "mismatched.caffemodel",
                      {"blob": "res5c_branch2c"}, network="mismatched.prototxt")


# --- the paper's shape: ResNet50 up to res4f, then Fig. 5's head (as the ports read the release) ---
class CaffeNet:
    def __init__(self, rng):
        self.proto = prototxt_input()
        self.weights = []
        self.rng = rng

    def conv(self, name, bottom, cin, cout, k, stride=1, relu=True, deconv=False, bias=True):
        pad = (k - 1) // 2 if not deconv else 1
        kind = "Deconvolution" if deconv else "Convolution"
        self.proto += caffe_layer(name, kind, bottom,
                                  "convolution_param { num_output: %d kernel_size: %d stride: %d "
                                  "pad: %d bias_term: %s }" % (cout, k, stride, pad,
                                                               "true" if bias else "false"))
        fan_in = cin * k * k
        shape = (cin, cout, k, k) if deconv else (cout, cin, k, k)
        w = self.rng.normal(0, math.sqrt(2.0 / fan_in), shape).astype(np.float32)
        blobs = [w] + ([np.zeros(cout, np.float32)] if bias else [])
        self.weights.append((name, kind, blobs))
        if relu:
            self.proto += 'layer { name: "%s_relu" type: "ReLU" bottom: "%s" top: "%s" }\n' % (
                name, name, name)
        return name

    def add(self, name, a, b, relu=True):
        self.proto += ('layer { name: "%s" type: "Eltwise" bottom: "%s" bottom: "%s" top: "%s" '
                       'eltwise_param { operation: SUM } }\n' % (name, a, b, name))
        if relu:
            self.proto += 'layer { name: "%s_relu" type: "ReLU" bottom: "%s" top: "%s" }\n' % (
                name, name, name)
        return name

    def bottleneck(self, name, bottom, cin, mid, cout, stride=1, project=False, suffix=""):
        a = self.conv(name + "_branch2a" + suffix, bottom, cin, mid, 1, stride)
        b = self.conv(name + "_branch2b" + suffix, a, mid, mid, 3)
        c = self.conv(name + "_branch2c" + suffix, b, mid, cout, 1, relu=False)
        short = bottom
        if project:
            short = self.conv(name + "_branch1" + suffix, bottom, cin, cout, 1, stride, relu=False)
        return self.add(name, c, short)


def write_vnect_shape(out):
    net = CaffeNet(np.random.default_rng(2017))
    x = net.conv("conv1", "data", 3, 64, 7, 2)
    net.proto += caffe_layer("pool1", "Pooling", x,
                             "pooling_param { pool: MAX kernel_size: 3 stride: 2 }")
    x = "pool1"
    x = net.bottleneck("res2a", x, 64, 64, 256, project=True)
    for s in "bc":
        x = net.bottleneck("res2" + s, x, 256, 64, 256)
    x = net.bottleneck("res3a", x, 256, 128, 512, stride=2, project=True)
    for s in "bcd":
        x = net.bottleneck("res3" + s, x, 512, 128, 512)
    x = net.bottleneck("res4a", x, 512, 256, 1024, stride=2, project=True)
    for s in "bcdef":
        x = net.bottleneck("res4" + s, x, 1024, 256, 1024)
    # Fig. 5 head: res5a (stride 1), res5b (256-128-256, no shortcut), two 4x4/2 deconvolutions
    # (63 parent-relative dX,dY,dZ channels and 128 features), bone lengths, concat, 3x3, 1x1 -> 84.
    x = net.bottleneck("res5a", x, 1024, 512, 1024, project=True, suffix="_new")
    a = net.conv("res5b_branch2a_new", x, 1024, 256, 1)
    b = net.conv("res5b_branch2b_new", a, 256, 128, 3)
    c = net.conv("res5b_branch2c_new", b, 128, 256, 1)
    d = net.conv("res5c_branch1a", c, 256, 3 * J, 4, 2, relu=False, deconv=True, bias=False)
    f = net.conv("res5c_branch2a", c, 256, 128, 4, 2, deconv=True, bias=False)
    net.proto += ('layer { name: "res5c_delta" type: "Slice" bottom: "%s" top: "res5c_dx" '
                  'top: "res5c_dy" top: "res5c_dz" slice_param { axis: 1 slice_point: %d '
                  'slice_point: %d } }\n' % (d, J, 2 * J))
    for t in ("dx", "dy", "dz"):
        net.proto += ('layer { name: "res5c_%s_sqr" type: "Eltwise" bottom: "res5c_%s" '
                      'bottom: "res5c_%s" top: "res5c_%s_sqr" eltwise_param { operation: PROD } }\n'
                      % (t, t, t, t))
    net.proto += ('layer { name: "res5c_bone_sqr" type: "Eltwise" bottom: "res5c_dx_sqr" '
                  'bottom: "res5c_dy_sqr" bottom: "res5c_dz_sqr" top: "res5c_bone_sqr" '
                  'eltwise_param { operation: SUM } }\n')
    net.proto += ('layer { name: "res5c_bone_length" type: "Power" bottom: "res5c_bone_sqr" '
                  'top: "res5c_bone_length" power_param { power: 0.5 } }\n')
    net.proto += ('layer { name: "res5c_branch2a_feat" type: "Concat" bottom: "%s" '
                  'bottom: "res5c_dx" bottom: "res5c_dy" bottom: "res5c_dz" '
                  'bottom: "res5c_bone_length" top: "res5c_branch2a_feat" }\n' % f)
    g = net.conv("res5c_branch2b", "res5c_branch2a_feat", 128 + 4 * J, 128, 3)
    net.conv("res5c_branch2c", g, 128, 4 * J, 1, relu=False, bias=False)
    with open(os.path.join(out, "vnect_shape.prototxt"), "w") as fh:
        fh.write(net.proto)
    write_caffemodel(os.path.join(out, "vnect_shape.caffemodel"), net.weights)
    write_description(os.path.join(out, "vnect_shape.json"), "caffe", "vnect_shape.caffemodel",
                      {"blob": "res5c_branch2c", "layout": "hxyz"}, network="vnect_shape.prototxt")


def main():
    out = sys.argv[1]
    os.makedirs(out, exist_ok=True)
    if "--benchmark" in sys.argv[2:]:
        write_vnect_shape(out)
        return
    write_planted(out)
    write_colour(out)
    write_mismatched(out)


if __name__ == "__main__":
    main()
