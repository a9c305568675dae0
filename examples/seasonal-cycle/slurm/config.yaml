# SPDX-License-Identifier: MIT
# Snakemake 7 profile: every rule instance is one Slurm job (sbatch), submitted from the folder
# where snakemake runs (a file system the nodes share). snakemake --profile slurm
cluster: "sbatch --parsable --job-name=ocast-{rule} --nodes=1 --ntasks=1 --cpus-per-task={threads} --mem=2G --output=slurm-{rule}-%j.log"
jobs: 12
latency-wait: 30
printshellcmds: true
keep-going: false
