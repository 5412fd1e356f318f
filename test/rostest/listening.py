"""Which addresses a process listens on, from /proc (Linux): for the loopback checks.

A socket a process holds is a link ``/proc/PID/fd/N -> socket:[INODE]``; the kernel's
tables /proc/net/tcp and tcp6 give each socket's inode, state (0A: listening) and local
address. ``ss -ltnp`` shows the same; reading /proc needs no tool and no parsing of its
output format.
"""
import ipaddress
import os
import socket
import struct


def _sockets(pid):
    inodes = set()
    for fd in os.listdir("/proc/%d/fd" % pid):
        try:
            target = os.readlink("/proc/%d/fd/%s" % (pid, fd))
        except OSError:  # closed meanwhile
            continue
        if target.startswith("socket:["):
            inodes.add(int(target[8:-1]))
    return inodes


def _address(hex_address, family):
    raw = bytes.fromhex(hex_address)
    if family == socket.AF_INET:
        return str(ipaddress.IPv4Address(struct.pack("<I", struct.unpack(">I", raw)[0])))
    words = struct.unpack(">4I", raw)  # four host-order 32-bit words
    return str(ipaddress.IPv6Address(b"".join(struct.pack("<I", w) for w in words)))


def listening_addresses(pid):
    """``[(address, port)]`` of the TCP sockets process ``pid`` listens on."""
    mine = _sockets(pid)
    found = []
    for table, family in (("/proc/net/tcp", socket.AF_INET), ("/proc/net/tcp6", socket.AF_INET6)):
        if not os.path.exists(table):
            continue
        with open(table) as f:
            next(f)
            for line in f:
                fields = line.split()
                local, state, inode = fields[1], fields[3], int(fields[9])
                if state == "0A" and inode in mine:
                    address, port = local.split(":")
                    found.append((_address(address, family), int(port, 16)))
    return found


def is_loopback(address):
    return ipaddress.ip_address(address).is_loopback
