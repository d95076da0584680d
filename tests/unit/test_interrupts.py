"""Ctrl-C and SIGTERM held over code that would lose them (quadbake/interrupts.py)."""

from __future__ import annotations

import os
import signal
import time

import pytest

from quadbake import interrupts


def test_a_ctrl_c_while_held_arrives_when_let_go():
    arrived = []
    with pytest.raises(KeyboardInterrupt):
        with interrupts.held():
            os.kill(os.getpid(), signal.SIGINT)
            time.sleep(0.05)
            arrived.append("not yet")
    assert arrived == ["not yet"]
