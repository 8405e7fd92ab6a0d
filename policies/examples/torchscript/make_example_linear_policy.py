#!/usr/bin/env python3
"""Writes example_linear_policy.pt: the "example linear policy" of docs/observation.md as a
TorchScript module, following the TorchScript calling convention documented there:

  forward(obs: Dict[str, Tensor]) -> Tensor [B, 23]
  attribute unipoint_inputs: List[str]   observation fields it reads
  attribute unipoint_spec_version: int   observation spec version it was written for

Run with Debian's PyTorch (python3-torch, for /usr/bin/python3):
  /usr/bin/python3 policies/examples/torchscript/make_example_linear_policy.py
"""
import os
from typing import Dict, List

import torch

PROPRIO, HISTORY, ACTIONS, IN = 75, 5, 23, 78


class ExampleLinearPolicy(torch.nn.Module):
    unipoint_inputs: List[str]
    unipoint_spec_version: int

    def __init__(self):
        super().__init__()
        w = torch.tensor([[((7 * j + 3 * i) % 17 - 8) / 64.0 for i in range(IN)]
                          for j in range(ACTIONS)], dtype=torch.float32)
        b = torch.tensor([(j - 11) / 32.0 for j in range(ACTIONS)], dtype=torch.float32)
        self.register_buffer("w", w)
        self.register_buffer("b", b)
        self.unipoint_inputs = ["proprio_history", "command"]
        self.unipoint_spec_version = 1

    def forward(self, obs: Dict[str, torch.Tensor]) -> torch.Tensor:
        x = torch.cat([obs["proprio_history"][:, -1, :], obs["command"]], dim=1)
        return torch.clamp(torch.addmm(self.b, x, self.w.t()), -1.0, 1.0)


def main():
    module = torch.jit.script(ExampleLinearPolicy())
    out = os.path.join(os.path.dirname(os.path.abspath(__file__)), "example_linear_policy.pt")
    module.save(out)
    print("wrote", out)


if __name__ == "__main__":
    main()
