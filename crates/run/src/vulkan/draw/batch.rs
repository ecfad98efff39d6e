//! Draws recorded once and submitted as often as asked: the [`Batch`] a benchmark
//! interleaves, and the one submit-and-wait every draw goes through.

use std::time::Instant;

use ash::vk;

use crate::vulkan::buffers::Resources;
use crate::{vk_check, Error};

/// What one submit of a prepared draw cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Timing {
    /// Timestamps around the render pass; `None` where the queue has none.
    pub gpu_ms: Option<f64>,
    /// Host wall time from submit to fence.
    pub submit_ms: f64,
}

/// Draws recorded once and submitted as often as asked, in any order: what a benchmark
/// needs to interleave the frames of several programs. It holds the [`Gpu`](crate::vulkan::Gpu) exclusively
/// (the queue needs external synchronization) until dropped.
pub struct Batch<'g> {
    pub(super) draws: Vec<Prepared<'g>>,
}

/// One draw with everything it needs, recorded and ready to submit.
pub(super) struct Prepared<'g> {
    /// Every object the draw made; they outlive the command buffer, which is one of them.
    pub r: Resources<'g>,
    /// The recorded primary command buffer: the uploads, the pass, the copies back.
    pub cmd: vk::CommandBuffer,
    /// Signalled by each submit; unsignalled again before the next.
    pub fence: vk::Fence,
    /// The two timestamps around the render pass, where the queue has them.
    pub queries: Option<vk::QueryPool>,
    /// One host-visible buffer per colour target and its length in bytes.
    pub readback: Vec<((vk::Buffer, vk::DeviceMemory), usize)>,
    /// Whether the fence has been signalled (and must be reset before the next submit).
    pub submitted: bool,
    /// Host wall time of `vkCreateGraphicsPipelines`.
    pub pipeline_ms: f64,
}

impl Batch<'_> {
    /// The draws recorded.
    pub fn len(&self) -> usize {
        self.draws.len()
    }

    /// Whether no draw was recorded.
    pub fn is_empty(&self) -> bool {
        self.draws.is_empty()
    }

    /// Host wall time of draw `i`'s `vkCreateGraphicsPipelines` (where lavapipe compiles
    /// the shaders).
    pub fn pipeline_ms(&self, i: usize) -> f64 {
        self.draws[i].pipeline_ms
    }

    /// Submits draw `i` and waits for it.
    pub fn submit(&mut self, i: usize) -> Result<Timing, Error> {
        self.draws[i].submit()
    }

    /// `warmup` untimed rounds of every draw, then `rounds` timed ones in a rotating order
    /// (round r starts at draw r mod n), so that the machine's drift hits every draw alike:
    /// each draw's GPU times, NaN where the queue has no timestamps. `after_round` hears of
    /// each finished timed round (a progress bar).
    pub fn interleaved(
        &mut self,
        warmup: u32,
        rounds: u32,
        mut after_round: impl FnMut(usize),
    ) -> Result<Vec<Vec<f64>>, Error> {
        let n = self.len();
        for _ in 0..warmup {
            for i in 0..n {
                self.submit(i)?;
            }
        }
        let mut times = vec![Vec::with_capacity(rounds as usize); n];
        for round in 0..rounds as usize {
            for j in 0..n {
                let i = (j + round) % n;
                times[i].push(self.submit(i)?.gpu_ms.unwrap_or(f64::NAN));
            }
            after_round(round);
        }
        Ok(times)
    }

    /// Draw `i`'s targets as its last submit left them.
    pub fn targets(&self, i: usize) -> Result<Vec<Vec<u8>>, Error> {
        let p = &self.draws[i];
        p.readback
            .iter()
            .map(|((_, memory), len)| p.r.read(*memory, *len))
            .collect()
    }
}

impl Prepared<'_> {
    fn submit(&mut self) -> Result<Timing, Error> {
        let gpu = self.r.gpu;
        let device = &gpu.device;
        if self.submitted {
            // SAFETY: the fence was signalled by the previous submit's wait; nothing waits
            // on it now.
            vk_check("vkResetFences", unsafe {
                device.reset_fences(&[self.fence])
            })?;
        }
        let cmds = [self.cmd];
        let submit = [vk::SubmitInfo::default().command_buffers(&cmds)];
        let started = Instant::now();
        // SAFETY: the queue is externally synchronized (the batch holds the `Gpu`
        // exclusively); the command buffer is recorded and not pending (the previous submit
        // was waited for); the fence is unsignalled.
        unsafe {
            vk_check(
                "vkQueueSubmit",
                device.queue_submit(gpu.queue, &submit, self.fence),
            )?;
            vk_check(
                "vkWaitForFences",
                device.wait_for_fences(&[self.fence], true, u64::MAX),
            )?;
        }
        self.submitted = true;
        let submit_ms = started.elapsed().as_secs_f64() * 1e3;
        let gpu_ms = match (self.queries, gpu.timestamp_period_ns) {
            (Some(q), Some(period)) => {
                let mut ticks = [0u64; 2];
                // SAFETY: both queries were written by the finished submit; 64-bit results.
                vk_check("vkGetQueryPoolResults", unsafe {
                    device.get_query_pool_results(
                        q,
                        0,
                        &mut ticks,
                        vk::QueryResultFlags::TYPE_64 | vk::QueryResultFlags::WAIT,
                    )
                })?;
                Some(ticks[1].wrapping_sub(ticks[0]) as f64 * period / 1e6)
            }
            _ => None,
        };
        Ok(Timing { gpu_ms, submit_ms })
    }
}
