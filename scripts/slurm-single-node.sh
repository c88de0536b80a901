#!/usr/bin/env bash
# Exercise the job-array path on a single-node SLURM from the distribution's packages (Debian 12, run as root):
# install, write a one-node slurm.conf, start munged, slurmctld, slurmd, then run the tiny preset in 3 array
# tasks + merge and compare with an unsharded run (every column but cpu_seconds). docs/reproduction.md.
#   scripts/slurm-single-node.sh /path/to/enskog
set -euo pipefail
bin="$(realpath "${1:?path to the enskog binary}")"
apt-get install -y -q slurm-wlm > /dev/null
host=$(hostname -s)
mkdir -p /etc/slurm /var/spool/slurmctld /var/spool/slurmd /var/log/slurm /run/munge
cat > /etc/slurm/slurm.conf <<CONF
ClusterName=local
SlurmctldHost=$host
SlurmUser=root
SlurmdUser=root
AuthType=auth/munge
StateSaveLocation=/var/spool/slurmctld
SlurmdSpoolDir=/var/spool/slurmd
ProctrackType=proctrack/linuxproc
TaskPlugin=task/none
SchedulerType=sched/backfill
SelectType=select/cons_tres
SelectTypeParameters=CR_Core
ReturnToService=2
SlurmctldLogFile=/var/log/slurm/slurmctld.log
SlurmdLogFile=/var/log/slurm/slurmd.log
NodeName=$host CPUs=$(nproc) State=UNKNOWN
PartitionName=debug Nodes=$host Default=YES MaxTime=INFINITE State=UP
CONF
[ -f /etc/munge/munge.key ] || mungekey -c
chown -R munge:munge /etc/munge /run/munge /var/lib/munge /var/log/munge
chmod 400 /etc/munge/munge.key
pgrep -x munged > /dev/null || su -s /bin/sh munge -c /usr/sbin/munged
pgrep -x slurmctld > /dev/null || /usr/sbin/slurmctld
pgrep -x slurmd > /dev/null || /usr/sbin/slurmd
sleep 3
sinfo
out=$(mktemp -d)
"$(dirname "$0")/slurm-reproduce.sh" submit all tiny 3 "$out/slurm" "$bin"
while squeue -h | grep -q .; do sleep 2; done
"$bin" reproduce all --preset tiny --out "$out/whole" > /dev/null 2>&1
for f in 1 2 3 4 5; do
    cmp <(cut -d, -f1-17 "$out/slurm/fig$f.csv") <(cut -d, -f1-17 "$out/whole/fig$f.csv")
    echo "fig$f: SLURM array (3 shards) + merge == unsharded"
done
